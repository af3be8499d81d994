#include <meshfrac/core/input_error.h>
#include <meshfrac/core/parameter_file.h>
#include <meshfrac/material/material_parameters.h>

namespace meshfrac
{
  namespace Material
  {
    const ChoiceNames<MaterialParameters::Model> &
    MaterialParameters::model_names()
    {
      static const ChoiceNames<Model> names{
        {"elastic", Model::elastic},
        {"rate-independent J2", Model::rate_independent_j2},
        {"Zhou viscoplastic", Model::zhou_viscoplastic}};
      return names;
    }



    void
    MaterialParameters::declare(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      prm.enter_subsection("Material");
      {
        prm.declare_entry(
          "Model",
          model_names().name(MaterialParameters().model),
          model_names().pattern(),
          "Bulk model: isotropic hypoelasticity; rate-independent J2 "
          "plasticity with the flow stress g(epsbar, T) of the Zhou model "
          "(its limit m -> infinity, for comparison); or the Zhou, "
          "Ravichandran and Rosakis (1996) thermo-viscoplastic model.");
        prm.declare_entry("Young's modulus",
                          "69e9",
                          Double(),
                          "Young's modulus E0 at the reference temperature "
                          "[Pa] (paper).");
        prm.declare_entry("Poisson's ratio",
                          "0.33",
                          Double(),
                          "Poisson's ratio nu0 at the reference temperature "
                          "(paper).");
        prm.declare_entry("Density",
                          "2719",
                          Double(),
                          "Mass density in the reference configuration "
                          "[kg/m^3] (paper).");
        prm.declare_entry("Yield stress",
                          "275e6",
                          Double(),
                          "Reference flow stress sigma0 [Pa] (paper; "
                          "misprinted there as GPa). Fracture uses Critical "
                          "stress factor times this value.");
        prm.declare_entry(
          "Reference strain",
          "0.001",
          Double(),
          "eps0 of the hardening law g = sigma0 (1 + epsbar/eps0)^N (...) "
          "(paper's value eps0 = 0.001; the paper also writes eps0 = "
          "sigma0/E = 0.004, which is not used).");
        prm.declare_entry("Strain hardening exponent",
                          "0.07",
                          Double(),
                          "N = 1/n of the hardening law (paper: 1/n = 0.07).");
        prm.declare_entry("Rate sensitivity exponent",
                          "100",
                          Double(),
                          "m of the power law epsbar_dot = epsdot0 "
                          "(sigmabar/g)^m (paper: 1/m = 0.01).");
        prm.declare_entry(
          "Reference strain rate",
          "1e-3",
          Double(),
          "epsdot0 of the power law [1/s]. Not in the paper, which calls g "
          "the stress-strain curve measured at quasi-static rate: default "
          "1e-3 1/s, the usual quasi-static tensile test rate "
          "(doc/theory.md section 3.3).");
        prm.declare_entry(
          "Thermal softening delta",
          "0.8",
          Double(),
          "delta of the thermal softening factor 1 - delta (exp((T - "
          "T0)/kappa) - 1). Not in the paper: default 0.8, the value of Zhou, "
          "Ravichandran and Rosakis (JMPS 44, 1996) for their C-300 steel "
          "(doc/theory.md section 3.3); 0 leaves the softening to sigma0(T) "
          "alone.");
        prm.declare_entry("Thermal softening kappa",
                          "500",
                          Double(),
                          "kappa of the thermal softening factor [K]. Not in "
                          "the paper: default 500 K, the value of Zhou et al. "
                          "(1996) for C-300 steel (doc/theory.md "
                          "section 3.3).");
        prm.declare_entry(
          "Reference temperature",
          "293",
          Double(),
          "T0 [K], the temperature at which E0, nu0, sigma0 and alpha0 hold "
          "and the origin of dT = T - T0 in paper eq. 18. Not in the paper: "
          "room temperature, 293 K (doc/theory.md section 3.3).");
        prm.declare_entry("Initial temperature",
                          "293",
                          Double(),
                          "Temperature of the undeformed material [K] "
                          "(room temperature, as the reference temperature).");
        prm.declare_entry(
          "Taylor-Quinney coefficient",
          "0.9",
          Double(),
          "beta, the fraction of plastic work converted into heat in rho "
          "c_p T_dot = beta sigmabar epsbar_dot. Not in the paper: 0.9, the "
          "customary value (Taylor and Quinney 1934).");
        prm.declare_entry(
          "Specific heat",
          "896",
          Double(),
          "c_p [J/(kg K)]. Not in the paper: 896 J/(kg K), the handbook value "
          "for Al 6061 at room temperature (ASM Handbook vol. 2).");
        prm.declare_entry("Thermal expansion coefficient",
                          "2.2e-5",
                          Double(),
                          "alpha0 [1/K] of alpha(T) = alpha0 + c dT (paper "
                          "eq. 18: 2.2e-5).");
        prm.declare_entry("Young's modulus linear temperature coefficient",
                          "1.6e6",
                          Double(),
                          "c1 [Pa/K] in E(T) = E0 - c1 dT - c2 dT^2 (paper "
                          "eq. 18).");
        prm.declare_entry("Young's modulus quadratic temperature coefficient",
                          "1e5",
                          Double(),
                          "c2 [Pa/K^2] in E(T) = E0 - c1 dT - c2 dT^2 (paper "
                          "eq. 18).");
        prm.declare_entry("Poisson's ratio temperature coefficient",
                          "5e-5",
                          Double(),
                          "c [1/K] in nu(T) = nu0 + c dT (paper eq. 18).");
        prm.declare_entry("Yield stress quadratic temperature coefficient",
                          "1.5e3",
                          Double(),
                          "c [Pa/K^2] in sigma0(T) = sigma0 - c dT^2 (paper "
                          "eq. 18).");
        prm.declare_entry("Thermal expansion temperature coefficient",
                          "1.6e-8",
                          Double(),
                          "c [1/K^2] in alpha(T) = alpha0 + c dT (paper eq. "
                          "18: 0.0016e-5).");
      }
      prm.leave_subsection();
    }



    void
    MaterialParameters::parse(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Material");
      {
        model                     = model_names().parse(prm.get("Model"));
        youngs_modulus            = prm.get_double("Young's modulus");
        poissons_ratio            = prm.get_double("Poisson's ratio");
        density                   = prm.get_double("Density");
        yield_stress              = prm.get_double("Yield stress");
        reference_strain          = prm.get_double("Reference strain");
        strain_hardening_exponent = prm.get_double("Strain hardening exponent");
        rate_sensitivity_exponent = prm.get_double("Rate sensitivity exponent");
        reference_strain_rate     = prm.get_double("Reference strain rate");
        thermal_softening_delta   = prm.get_double("Thermal softening delta");
        thermal_softening_kappa   = prm.get_double("Thermal softening kappa");
        reference_temperature     = prm.get_double("Reference temperature");
        initial_temperature       = prm.get_double("Initial temperature");
        taylor_quinney_coefficient =
          prm.get_double("Taylor-Quinney coefficient");
        specific_heat     = prm.get_double("Specific heat");
        thermal_expansion = prm.get_double("Thermal expansion coefficient");
        youngs_modulus_linear_coefficient =
          prm.get_double("Young's modulus linear temperature coefficient");
        youngs_modulus_quadratic_coefficient =
          prm.get_double("Young's modulus quadratic temperature coefficient");
        poissons_ratio_coefficient =
          prm.get_double("Poisson's ratio temperature coefficient");
        yield_stress_quadratic_coefficient =
          prm.get_double("Yield stress quadratic temperature coefficient");
        thermal_expansion_coefficient =
          prm.get_double("Thermal expansion temperature coefficient");
      }
      prm.leave_subsection();

      const auto require_positive = [](const std::string &entry,
                                       const double       value) {
        require_input(value > 0,
                      describe_entry("Material/" + entry, value) +
                        " must be positive");
      };
      require_positive("Young's modulus", youngs_modulus);
      require_input(poissons_ratio > -1 && poissons_ratio < 0.5,
                    describe_entry("Material/Poisson's ratio", poissons_ratio) +
                      " must lie in (-1, 0.5)");
      require_positive("Density", density);
      require_positive("Yield stress", yield_stress);
      require_positive("Reference strain", reference_strain);
      require_input(strain_hardening_exponent >= 0 &&
                      strain_hardening_exponent < 1,
                    describe_entry("Material/Strain hardening exponent",
                                   strain_hardening_exponent) +
                      " must lie in [0, 1)");
      require_input(rate_sensitivity_exponent >= 1,
                    describe_entry("Material/Rate sensitivity exponent",
                                   rate_sensitivity_exponent) +
                      " must be at least 1");
      require_positive("Reference strain rate", reference_strain_rate);
      require_input(thermal_softening_delta >= 0,
                    describe_entry("Material/Thermal softening delta",
                                   thermal_softening_delta) +
                      " must not be negative");
      require_positive("Thermal softening kappa", thermal_softening_kappa);
      require_positive("Reference temperature", reference_temperature);
      require_positive("Initial temperature", initial_temperature);
      require_input(taylor_quinney_coefficient >= 0 &&
                      taylor_quinney_coefficient <= 1,
                    describe_entry("Material/Taylor-Quinney coefficient",
                                   taylor_quinney_coefficient) +
                      " must lie in [0, 1]");
      require_positive("Specific heat", specific_heat);
    }
  } // namespace Material
} // namespace meshfrac
