#include <algorithm>
#include <array>
#include <cmath>
#include <deal.II/base/utilities.h>
#include <iterator>
#include <meshfrac/core/input_error.h>
#include <meshfrac/core/parameter_file.h>
#include <meshfrac/loading/gas_parameters.h>
#include <memory>

namespace meshfrac
{
  namespace Loading
  {
    namespace
    {
      /**
       * The two-gamma fit to the equilibrium CJ state of C2H4 + 3 O2 at
       * T1 = 295 K (gamma1 = 1.341, W1 = 31.0 g/mol): at each p1 the gamma2,
       * W2 and q with which TwoGammaGas::chapman_jouguet() gives the
       * equilibrium U_CJ, P_CJ and T_CJ of scripts/cj_equilibrium.py
       * (GRI-Mech 3.0 thermodynamics; printed by its option --cxx; the
       * equilibrium rows are in doc/detonation.md).
       */
      struct FitRow
      {
        double initial_pressure, gamma, molar_mass, heat_release;
      };
      constexpr std::array<FitRow, 11> equilibrium_fit_table{{
        {40000, 1.132392, 0.0223745, 9.671091e+06},
        {60000, 1.134878, 0.0225052, 9.634962e+06},
        {80000, 1.136642, 0.0226016, 9.611082e+06},
        {100000, 1.138008, 0.0226784, 9.593689e+06},
        {120000, 1.139121, 0.0227426, 9.580275e+06},
        {140000, 1.140058, 0.0227978, 9.569532e+06},
        {160000, 1.140866, 0.0228464, 9.560693e+06},
        {180000, 1.141576, 0.0228899, 9.553273e+06},
        {200000, 1.142209, 0.0229293, 9.546946e+06},
        {250000, 1.143538, 0.0230141, 9.534564e+06},
        {300000, 1.144614, 0.0230849, 9.525527e+06},
      }};
      static_assert(equilibrium_fit_table.front().initial_pressure ==
                        GasParameters::minimum_fit_pressure &&
                      equilibrium_fit_table.back().initial_pressure ==
                        GasParameters::maximum_fit_pressure,
                    "the fit's range is its table's");



      /**
       * A number (at least @p lower) or the keyword "equilibrium fit": the
       * pattern of Product gamma, Product molar mass and Heat release.
       */
      class NumberOrFit : public dealii::Patterns::PatternBase
      {
      public:
        explicit NumberOrFit(const double lower)
          : number(lower)
        {
        }

        bool
        match(const std::string &value) const override
        {
          return dealii::Utilities::trim(value) ==
                   GasParameters::equilibrium_fit_keyword ||
                 number.match(value);
        }

        std::string
        description(const OutputStyle style = Machine) const override
        {
          return number.description(style) + " or " +
                 GasParameters::equilibrium_fit_keyword;
        }

        std::unique_ptr<dealii::Patterns::PatternBase>
        clone() const override
        {
          return std::make_unique<NumberOrFit>(*this);
        }

      private:
        dealii::Patterns::Double number;
      };



      std::optional<double>
      number_or_fit(dealii::ParameterHandler &prm, const std::string &entry)
      {
        if (dealii::Utilities::trim(prm.get(entry)) ==
            GasParameters::equilibrium_fit_keyword)
          return std::nullopt;
        return prm.get_double(entry);
      }
    } // namespace



    ProductConstants
    GasParameters::equilibrium_fit(const double p1)
    {
      require_input(p1 >= minimum_fit_pressure && p1 <= maximum_fit_pressure,
                    "the initial pressure " + format_number(p1) +
                      " Pa is outside the range " +
                      format_number(minimum_fit_pressure) + " .. " +
                      format_number(maximum_fit_pressure) +
                      " Pa of the equilibrium fit of the Gas entries "
                      "Product gamma, Product molar mass and Heat release: "
                      "give them numbers");
      // The first row above p1 (the last row for p1 at the top of the range).
      const auto upper = std::min(
        std::upper_bound(equilibrium_fit_table.begin() + 1,
                         equilibrium_fit_table.end(),
                         p1,
                         [](const double p, const FitRow &row) {
                           return p < row.initial_pressure;
                         }),
        equilibrium_fit_table.end() - 1);
      const FitRow &a = *std::prev(upper), &b = *upper;
      const double  w = std::log(p1 / a.initial_pressure) /
                       std::log(b.initial_pressure / a.initial_pressure);
      const auto linear = [w](const double at_a, const double at_b) {
        return (1 - w) * at_a + w * at_b;
      };
      return {linear(a.gamma, b.gamma),
              linear(a.molar_mass, b.molar_mass),
              linear(a.heat_release, b.heat_release)};
    }



    ProductConstants
    GasParameters::product_constants() const
    {
      if (product_gamma && product_molar_mass && heat_release)
        return {*product_gamma, *product_molar_mass, *heat_release};
      const ProductConstants fit = equilibrium_fit(initial_pressure);
      return {product_gamma.value_or(fit.gamma),
              product_molar_mass.value_or(fit.molar_mass),
              heat_release.value_or(fit.heat_release)};
    }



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
                          "Initial pressure p1 of the unburnt mixture [Pa]; "
                          "the default (equilibrium fit) Product gamma, "
                          "Product molar mass and Heat release follow it.");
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
        const std::string fit = GasParameters::equilibrium_fit_keyword;
        const std::string by_default =
          " By default (" + fit +
          ") the two-gamma fit to the equilibrium CJ state of C2H4 + 3 O2 at "
          "T1 = 295 K at the Initial pressure (40 .. 300 kPa; U_CJ, P_CJ and "
          "T_CJ within 0.01% of the equilibrium values over 80 .. 180 kPa, "
          "doc/detonation.md); a number is used at every initial pressure.";
        prm.declare_entry("Product gamma",
                          fit,
                          NumberOrFit(1),
                          "Ratio of specific heats gamma2 of the products." +
                            by_default);
        prm.declare_entry("Product molar mass",
                          fit,
                          NumberOrFit(0),
                          "Molar mass W2 of the products [kg/mol]; it enters "
                          "only the temperature." +
                            by_default);
        prm.declare_entry("Heat release",
                          fit,
                          NumberOrFit(0),
                          "Chemical energy q released per unit mass when "
                          "reactants become products [J/kg]." +
                            by_default);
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
        product_gamma       = number_or_fit(prm, "Product gamma");
        product_molar_mass  = number_or_fit(prm, "Product molar mass");
        heat_release        = number_or_fit(prm, "Heat release");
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
      if (product_gamma)
        require("Product gamma",
                *product_gamma,
                *product_gamma > 1,
                "must be larger than 1");
      if (product_molar_mass)
        require("Product molar mass",
                *product_molar_mass,
                *product_molar_mass > 0,
                "must be positive");
      if (!product_gamma || !product_molar_mass || !heat_release)
        require("Initial pressure",
                initial_pressure,
                initial_pressure >= minimum_fit_pressure &&
                  initial_pressure <= maximum_fit_pressure,
                "is outside the range " + format_number(minimum_fit_pressure) +
                  " .. " + format_number(maximum_fit_pressure) +
                  " Pa of the equilibrium fit of Product gamma, Product "
                  "molar mass and Heat release: give them numbers");
    }



    std::vector<std::pair<std::string, double>>
    GasParameters::named_values() const
    {
      const ProductConstants products = product_constants();
      return {{"initial_pressure", initial_pressure},
              {"initial_temperature", initial_temperature},
              {"reactant_gamma", reactant_gamma},
              {"reactant_molar_mass", reactant_molar_mass},
              {"product_gamma", products.gamma},
              {"product_molar_mass", products.molar_mass},
              {"heat_release", products.heat_release}};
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
