#ifndef meshfrac_material_thermoelastic_properties_h
#define meshfrac_material_thermoelastic_properties_h

#include <algorithm>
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
     * well-posed elastic response. The per-point functions are inline:
     * the material update calls them at every point of every step.
     */
    class ThermoelasticProperties
    {
    public:
      /// Take the constants from @p parameters.
      explicit ThermoelasticProperties(const MaterialParameters &parameters);

      /// Young's modulus E(T) [Pa].
      double
      youngs_modulus(const double temperature) const
      {
        const double dT = temperature - reference_temperature;
        return std::max(youngs_modulus_0 - youngs_modulus_linear * dT -
                          youngs_modulus_quadratic * dT * dT,
                        minimum_modulus_fraction * youngs_modulus_0);
      }

      /// Poisson's ratio nu(T).
      double
      poissons_ratio(const double temperature) const
      {
        return std::min(poissons_ratio_0 +
                          poissons_ratio_slope *
                            (temperature - reference_temperature),
                        maximum_poissons_ratio);
      }

      /// The shear and bulk moduli at one temperature.
      struct Moduli
      {
        /// G [Pa].
        double shear;
        /// K [Pa].
        double bulk;
      };

      /**
       * G = E / (2 (1 + nu)) and K = E / (3 (1 - 2 nu)) at @p temperature.
       * At T0 their values are computed once: the material update asks at
       * every point, and a point that has not heated is exactly at T0.
       */
      Moduli
      moduli(const double temperature) const
      {
        return temperature == reference_temperature ?
                 reference_moduli :
                 moduli_formula(temperature);
      }

      /// Shear modulus G [Pa] (see moduli()).
      double
      shear_modulus(const double temperature) const
      {
        return moduli(temperature).shear;
      }

      /// Bulk modulus K [Pa] (see moduli()).
      double
      bulk_modulus(const double temperature) const
      {
        return moduli(temperature).bulk;
      }

      /// Linear thermal expansion coefficient alpha(T) [1/K].
      double
      thermal_expansion(const double temperature) const
      {
        return thermal_expansion_0 +
               thermal_expansion_slope * (temperature - reference_temperature);
      }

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
      /// moduli() by its formulas.
      Moduli
      moduli_formula(const double temperature) const
      {
        const double E  = youngs_modulus(temperature);
        const double nu = poissons_ratio(temperature);
        return {E / (2 * (1 + nu)), E / (3 * (1 - 2 * nu))};
      }

      /// Lower bound of E(T) as a fraction of E0 (see the class comment).
      static constexpr double minimum_modulus_fraction = 0.01;
      /// Upper bound of nu(T).
      static constexpr double maximum_poissons_ratio = 0.49;

      const double youngs_modulus_0;
      const double youngs_modulus_linear;
      const double youngs_modulus_quadratic;
      const double poissons_ratio_0;
      const double poissons_ratio_slope;
      const double thermal_expansion_0;
      const double thermal_expansion_slope;
      const double reference_temperature;
      const double reference_density;
      /// moduli_formula() at T0 (bitwise what it gives there).
      const Moduli reference_moduli;
    };
  } // namespace Material
} // namespace meshfrac

#endif
