#ifndef meshfrac_loading_gas_parameters_h
#define meshfrac_loading_gas_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace meshfrac
{
  namespace Loading
  {
    /// The constants of the products in the two-gamma model.
    struct ProductConstants
    {
      /// gamma2.
      double gamma;
      /// W2 [kg/mol].
      double molar_mass;
      /// q [J/kg].
      double heat_release;
    };



    /**
     * Subsection Gas: the initial state and the constants of the perfect-gas
     * "two-gamma" model of the detonable mixture (reactants gamma1, W1;
     * products gamma2, W2; heat release q per unit mass). The same
     * subsection appears in meshfrac-detonation and inside meshfrac's
     * subsection Loading, so that one parameter section describes the gas
     * of the Taylor wave and of the pressure table.
     *
     * The defaults describe stoichiometric C2H4 + 3 O2 at 100 kPa and 295 K.
     * gamma1 and W1 are the reactant values of doc/theory.md section 7.
     * gamma2, W2 and q are by default (entry value "equilibrium fit", an
     * empty optional here) taken from equilibrium_fit() at the initial
     * pressure: the two-gamma constants that reproduce the equilibrium CJ
     * state (U_CJ, P_CJ, T_CJ) of scripts/cj_equilibrium.py, so that the CJ
     * state follows p1 (doc/detonation.md). A number given for any of the
     * three is used as a constant at every p1, as before.
     */
    struct GasParameters
    {
      /// The value of Product gamma, Product molar mass and Heat release
      /// that selects equilibrium_fit().
      static constexpr const char *equilibrium_fit_keyword = "equilibrium fit";

      /// p1 [Pa].
      double initial_pressure = 100e3;
      /// T1 [K].
      double initial_temperature = 295;
      /// gamma1 of the reactants.
      double reactant_gamma = 1.341;
      /// W1 [kg/mol].
      double reactant_molar_mass = 0.0310;
      /// gamma2 of the products; empty: the equilibrium fit at p1.
      std::optional<double> product_gamma;
      /// W2 [kg/mol]; empty: the equilibrium fit at p1.
      std::optional<double> product_molar_mass;
      /// q [J/kg], released when reactants become products; empty: the
      /// equilibrium fit at p1.
      std::optional<double> heat_release;

      /**
       * gamma2, W2 and q in use: each the value set, or else that of
       * equilibrium_fit(initial_pressure) (which throws an InputError if p1
       * is outside the fit's range).
       */
      ProductConstants
      product_constants() const;

      /**
       * The two-gamma fit to the equilibrium Chapman-Jouguet state of
       * C2H4 + 3 O2 at T1 = 295 K with gamma1 = 1.341 and W1 = 31.0 g/mol
       * (the defaults): gamma2, W2 and q linear in ln p1 between rows at
       * 40, 60, ..., 200, 250 and 300 kPa, each row solved in closed form
       * so that the model's U_CJ, P_CJ and T_CJ are the equilibrium values
       * of scripts/cj_equilibrium.py (GRI-Mech 3.0 thermodynamics). Between
       * the rows the model stays within 0.01% of the equilibrium U_CJ and
       * P_CJ over 80-180 kPa (doc/detonation.md). Throws an InputError for
       * p1 outside [minimum_fit_pressure, maximum_fit_pressure].
       */
      static ProductConstants
      equilibrium_fit(double initial_pressure);

      /// The lowest initial pressure of equilibrium_fit() [Pa].
      static constexpr double minimum_fit_pressure = 40e3;
      /// The highest initial pressure of equilibrium_fit() [Pa].
      static constexpr double maximum_fit_pressure = 300e3;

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
       * entry names: what a pressure table records about its gas. gamma2,
       * W2 and q are the values in use (product_constants()).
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
