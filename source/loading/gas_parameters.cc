#include <meshfrac/core/input_error.h>
#include <meshfrac/core/parameter_file.h>
#include <meshfrac/loading/gas_parameters.h>

namespace meshfrac
{
  namespace Loading
  {
    void
    GasParameters::declare(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      const GasParameters defaults;
      prm.enter_subsection("Gas");
      {
        prm.declare_entry("Initial pressure",
                          format_number(defaults.initial_pressure),
                          Double(0),
                          "Initial pressure p1 of the unburnt mixture [Pa].");
        prm.declare_entry("Initial temperature",
                          format_number(defaults.initial_temperature),
                          Double(0),
                          "Initial temperature T1 of the unburnt mixture [K].");
        prm.declare_entry("Reactant gamma",
                          format_number(defaults.reactant_gamma),
                          Double(1),
                          "Ratio of specific heats gamma1 of the reactants "
                          "(C2H4 + 3 O2: 1.341, doc/verification.md "
                          "section 6.1).");
        prm.declare_entry("Reactant molar mass",
                          format_number(defaults.reactant_molar_mass),
                          Double(0),
                          "Molar mass W1 of the reactants [kg/mol] "
                          "(C2H4 + 3 O2: 0.0310).");
        prm.declare_entry("Product gamma",
                          format_number(defaults.product_gamma),
                          Double(1),
                          "Ratio of specific heats gamma2 of the products; "
                          "fitted with the heat release so that U_CJ and "
                          "P_CJ / p1 match the equilibrium CJ values of "
                          "C2H4 + 3 O2 at 100 and 180 kPa within 0.6% and "
                          "1.1% (doc/detonation.md).");
        prm.declare_entry("Product molar mass",
                          format_number(defaults.product_molar_mass),
                          Double(0),
                          "Molar mass W2 of the products [kg/mol]; it enters "
                          "only the CJ temperature and is fitted to the "
                          "equilibrium T_CJ (within 1.6%).");
        prm.declare_entry("Heat release",
                          format_number(defaults.heat_release),
                          Double(0),
                          "Chemical energy q released per unit mass when "
                          "reactants become products [J/kg] (fitted, see "
                          "Product gamma).");
      }
      prm.leave_subsection();
    }



    void
    GasParameters::parse(dealii::ParameterHandler &prm, const std::string &path)
    {
      prm.enter_subsection("Gas");
      {
        initial_pressure    = prm.get_double("Initial pressure");
        initial_temperature = prm.get_double("Initial temperature");
        reactant_gamma      = prm.get_double("Reactant gamma");
        reactant_molar_mass = prm.get_double("Reactant molar mass");
        product_gamma       = prm.get_double("Product gamma");
        product_molar_mass  = prm.get_double("Product molar mass");
        heat_release        = prm.get_double("Heat release");
      }
      prm.leave_subsection();

      const auto require = [&path](const std::string &entry,
                                   const double       value,
                                   const bool         ok,
                                   const std::string &what) {
        require_input(ok,
                      describe_entry(path + "/" + entry, value) + " " + what);
      };
      require("Initial pressure",
              initial_pressure,
              initial_pressure > 0,
              "must be positive");
      require("Initial temperature",
              initial_temperature,
              initial_temperature > 0,
              "must be positive");
      require("Reactant gamma",
              reactant_gamma,
              reactant_gamma > 1,
              "must be larger than 1");
      require("Reactant molar mass",
              reactant_molar_mass,
              reactant_molar_mass > 0,
              "must be positive");
      require("Product gamma",
              product_gamma,
              product_gamma > 1,
              "must be larger than 1");
      require("Product molar mass",
              product_molar_mass,
              product_molar_mass > 0,
              "must be positive");
    }



    std::vector<std::pair<std::string, double>>
    GasParameters::named_values() const
    {
      return {{"initial_pressure", initial_pressure},
              {"initial_temperature", initial_temperature},
              {"reactant_gamma", reactant_gamma},
              {"reactant_molar_mass", reactant_molar_mass},
              {"product_gamma", product_gamma},
              {"product_molar_mass", product_molar_mass},
              {"heat_release", heat_release}};
    }



    std::vector<std::string>
    GasParameters::entry_names()
    {
      return {"Initial pressure",
              "Initial temperature",
              "Reactant gamma",
              "Reactant molar mass",
              "Product gamma",
              "Product molar mass",
              "Heat release"};
    }
  } // namespace Loading
} // namespace meshfrac
