#ifndef meshfrac_material_flow_stress_h
#define meshfrac_material_flow_stress_h

#include <meshfrac/material/material_parameters.h>

namespace meshfrac
{
  namespace Material
  {
    /**
     * The quasi-static flow stress of the Zhou model
     * (doc/theory.md section 3.2),
     *
     *     g(epsbar, T) = sigma0(T) (1 + epsbar/eps0)^N
     *                    (1 - delta (exp((T - T0)/kappa) - 1)),
     *     sigma0(T)    = sigma0 - c dT^2.
     *
     * Both temperature factors reach zero a few hundred kelvin above T0
     * (with the Al 6061-T6 defaults: sigma0(T) at dT = 428 K, the softening
     * factor at dT = 405 K), where the laws of paper eq. 18 no longer hold.
     * Their product is kept above 0.1% of sigma0: the material has then
     * practically no strength, but g stays positive so that the power law
     * and the return mappings remain defined.
     */
    class FlowStress
    {
    public:
      /// Take the constants from @p parameters.
      explicit FlowStress(const MaterialParameters &parameters);

      /**
       * The temperature part sigma0(T) (1 - delta (exp((T - T0)/kappa) -
       * 1)) [Pa], with the lower bound of the class comment.
       */
      double
      softened_yield_stress(double temperature) const;

      /// The hardening part (1 + epsbar/eps0)^N.
      double
      hardening_factor(double equivalent_plastic_strain) const;

      /// d ln g / d epsbar = N / (eps0 + epsbar).
      double
      logarithmic_hardening_slope(double equivalent_plastic_strain) const;

      /// g(epsbar, T) [Pa].
      double
      operator()(double equivalent_plastic_strain, double temperature) const;

    private:
      const double yield_stress;
      const double yield_stress_quadratic;
      const double reference_strain;
      const double hardening_exponent;
      const double softening_delta;
      const double softening_kappa;
      const double reference_temperature;
      /// softened_yield_stress() at T0 by its formula (bitwise what it gives
      /// there; a point that has not heated is exactly at T0).
      const double reference_softened_yield_stress;

      /// softened_yield_stress() by its formula.
      double
      softened_yield_stress_formula(double temperature) const;
    };
  } // namespace Material
} // namespace meshfrac

#endif
