#ifndef meshfrac_material_thermoelastic_properties_h
#define meshfrac_material_thermoelastic_properties_h

#include <meshfrac/material/material_parameters.h>

namespace meshfrac
{
  namespace Material
  {
    /**
     * The temperature-dependent isotropic elastic constants of paper eq. 18
     * (doc/theory.md section 3.2), dT = T - T0:
     *
     *     E(T)     = E0 - c1 dT - c2 dT^2
     *     nu(T)    = nu0 + c dT
     *     alpha(T) = alpha0 + c dT
     *
     * The quadratic law for E reaches zero near dT = 820 K and nu reaches 0.5
     * far above melting; E is kept above 1% of E0 and nu below 0.49 there so
     * that a point that has lost its strength (see FlowStress) still has a
     * well-posed elastic response.
     */
    class ThermoelasticProperties
    {
    public:
      /// Take the constants from @p parameters.
      explicit ThermoelasticProperties(const MaterialParameters &parameters);

      /// Young's modulus E(T) [Pa].
      double
      youngs_modulus(double temperature) const;

      /// Poisson's ratio nu(T).
      double
      poissons_ratio(double temperature) const;

      /// Shear modulus G = E / (2 (1 + nu)) [Pa].
      double
      shear_modulus(double temperature) const;

      /// Bulk modulus K = E / (3 (1 - 2 nu)) [Pa].
      double
      bulk_modulus(double temperature) const;

      /// Linear thermal expansion coefficient alpha(T) [1/K].
      double
      thermal_expansion(double temperature) const;

      /**
       * Dilatational wave speed c_d = sqrt((K + 4 G / 3) / rho0) [m/s], the
       * speed that limits the explicit time step (6132 m/s for Al 6061-T6
       * at T0). Measured in the reference configuration, as the total
       * Lagrangian solver needs it.
       */
      double
      dilatational_wave_speed(double temperature) const;

      /// Mass density in the reference configuration [kg/m^3].
      double
      density() const;

    private:
      const double youngs_modulus_0;
      const double youngs_modulus_linear;
      const double youngs_modulus_quadratic;
      const double poissons_ratio_0;
      const double poissons_ratio_slope;
      const double thermal_expansion_0;
      const double thermal_expansion_slope;
      const double reference_temperature;
      const double reference_density;
    };
  } // namespace Material
} // namespace meshfrac

#endif
