#ifndef meshfrac_loading_gas_parameters_h
#define meshfrac_loading_gas_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <string>
#include <utility>
#include <vector>

namespace meshfrac
{
  namespace Loading
  {
    /**
     * Subsection Gas: the initial state and the constants of the perfect-gas
     * "two-gamma" model of the detonable mixture (reactants gamma1, W1;
     * products gamma2, W2; heat release q per unit mass). The same
     * subsection appears in meshfrac-detonation and inside meshfrac's
     * subsection Loading, so that one parameter section describes the gas
     * of the Taylor wave and of the pressure table.
     *
     * The defaults describe stoichiometric C2H4 + 3 O2 at 100 kPa and 295 K.
     * gamma1 and W1 are the reference values of doc/verification.md section
     * 6.1; gamma2, W2 and q are fitted (scripts/detonation_fit_two_gamma.py,
     * doc/detonation.md): with constant gammas the model's U_CJ and P_CJ / p1
     * do not depend on p1, so gamma2 and q make U_CJ and P_CJ / p1 the
     * geometric means of the equilibrium values at 100 and 180 kPa (errors
     * +-0.6% and +-1.1%), and W2, which enters only T_CJ, makes T_CJ the
     * geometric mean of the two equilibrium temperatures.
     */
    struct GasParameters
    {
      /// p1 [Pa].
      double initial_pressure = 100e3;
      /// T1 [K].
      double initial_temperature = 295;
      /// gamma1 of the reactants.
      double reactant_gamma = 1.341;
      /// W1 [kg/mol].
      double reactant_molar_mass = 0.0310;
      /// gamma2 of the products.
      double product_gamma = 1.1396;
      /// W2 [kg/mol].
      double product_molar_mass = 0.02278;
      /// q [J/kg], released when reactants become products.
      double heat_release = 9.582e6;

      /**
       * Declare subsection Gas inside the subsection that @p prm is in.
       */
      static void
      declare(dealii::ParameterHandler &prm);

      /**
       * Read subsection Gas from the current subsection of @p prm and
       * validate the values; @p path (e.g. "Loading/Gas") names the
       * subsection in error messages.
       */
      void
      parse(dealii::ParameterHandler &prm, const std::string &path);

      /**
       * The values as (name, value) pairs with machine-friendly names
       * (initial_pressure, ...), in declaration order, paired with the
       * entry names: what a pressure table records about its gas.
       */
      std::vector<std::pair<std::string, double>>
      named_values() const;

      /// The prm entry name of each value of named_values(), same order.
      static std::vector<std::string>
      entry_names();
    };
  } // namespace Loading
} // namespace meshfrac

#endif
