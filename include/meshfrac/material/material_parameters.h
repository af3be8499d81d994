#ifndef meshfrac_material_material_parameters_h
#define meshfrac_material_material_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <meshfrac/core/choice.h>
#include <string>

namespace meshfrac
{
  namespace Material
  {
    /**
     * Subsection Material: the bulk constitutive model and its constants
     * (doc/theory.md section 3.3; defaults are Al 6061-T6). The entries
     * document where each default comes from; the constants that the paper does
     * not give are listed in doc/material.md.
     */
    struct MaterialParameters
    {
      /// The bulk model (Material/Model).
      enum class Model
      {
        /// Isotropic hypoelasticity.
        elastic,
        /// Rate-independent J2 plasticity with the flow stress g(epsbar, T) of
        /// the Zhou model (its limit m -> infinity).
        rate_independent_j2,
        /// The thermo-viscoplastic model of Zhou, Ravichandran and Rosakis
        /// (1996).
        zhou_viscoplastic
      };

      /// The names of the choices in the parameter file.
      static const ChoiceNames<Model> &
      model_names();

      /// The bulk model (Material/Model).
      Model  model          = Model::zhou_viscoplastic;
      /// Young's modulus E0 at the reference temperature [Pa].
      double youngs_modulus = 69e9;
      /// Poisson's ratio nu0 at the reference temperature.
      double poissons_ratio = 0.33;
      /// Mass density in the reference configuration [kg/m^3].
      double density        = 2719;
      /// Reference flow stress sigma0 [Pa].
      double yield_stress   = 275e6;

      /// eps0 of the hardening law g = sigma0 (1 + epsbar/eps0)^N ...
      double reference_strain = 0.001;
      /// N = 1/n of the hardening law.
      double strain_hardening_exponent = 0.07;
      /// m of the power law epsbar_dot = epsdot0 (sigmabar/g)^m.
      double rate_sensitivity_exponent = 100;
      /// epsdot0 [1/s].
      double reference_strain_rate = 1e-3;
      /// delta of the thermal softening factor 1 - delta (exp((T-T0)/kappa) -
      /// 1).
      double thermal_softening_delta = 0.8;
      /// kappa [K].
      double thermal_softening_kappa = 500;
      /// T0 [K], the temperature of E0, nu0, sigma0 and alpha0.
      double reference_temperature = 293;
      /// Temperature of the undeformed material [K].
      double initial_temperature = 293;
      /// beta, the fraction of plastic work converted into heat.
      double taylor_quinney_coefficient = 0.9;
      /// c_p [J/(kg K)].
      double specific_heat = 896;
      /// alpha0 [1/K].
      double thermal_expansion = 2.2e-5;

      /// @name Temperature coefficients of paper eq. 18 (dT = T - T0)
      /** @{ */
      /// E(T) = E0 - c1 dT - c2 dT^2: c1 [Pa/K].
      double youngs_modulus_linear_coefficient = 1.6e6;
      /// c2 [Pa/K^2].
      double youngs_modulus_quadratic_coefficient = 1e5;
      /// nu(T) = nu0 + c dT: c [1/K].
      double poissons_ratio_coefficient = 5e-5;
      /// sigma0(T) = sigma0 - c dT^2: c [Pa/K^2].
      double yield_stress_quadratic_coefficient = 1.5e3;
      /// alpha(T) = alpha0 + c dT: c [1/K^2].
      double thermal_expansion_coefficient = 1.6e-8;
      /// @}

      /// Declare subsection Material in @p prm.
      static void
      declare(dealii::ParameterHandler &prm);

      /// Read the values from @p prm and validate them (throws InputError).
      void
      parse(dealii::ParameterHandler &prm);
    };
  } // namespace Material
} // namespace meshfrac

#endif
