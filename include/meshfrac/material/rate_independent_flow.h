#ifndef meshfrac_material_rate_independent_flow_h
#define meshfrac_material_rate_independent_flow_h

#include <meshfrac/material/flow_stress.h>

namespace meshfrac
{
  namespace Material
  {
    /**
     * Rate-independent J2 plasticity with isotropic hardening by the Zhou
     * flow stress g(epsbar, T) (FlowStress): the limit m -> infinity of
     * PowerLawFlow. The flow rule of HypoelasticModel.
     */
    class RateIndependentFlow
    {
    public:
      /// Take the constants from @p parameters.
      explicit RateIndependentFlow(const MaterialParameters &parameters);

      /// The flow rule of a step of any length: this one (the time step
      /// does not matter).
      const RateIndependentFlow &
      step(double /*time_step*/) const
      {
        return *this;
      }

      /**
       * The increment Delta epsbar of the radial return: zero if the trial
       * equivalent stress @p trial_stress does not exceed g(epsbar_n, T),
       * else the root of
       *
       *     trial_stress - 3 G Delta epsbar = g(epsbar_n + Delta epsbar, T).
       *
       * The left side minus the right is convex and decreasing in Delta
       * epsbar (g is concave for N < 1), so Newton's method started at zero
       * converges monotonically.
       *
       * @p three_shear_modulus is 3 G, @p equivalent_plastic_strain epsbar_n,
       * @p temperature the temperature of the step.
       */
      double
      plastic_strain_increment(double trial_stress,
                               double three_shear_modulus,
                               double equivalent_plastic_strain,
                               double temperature) const;

      /// The flow stress g.
      const FlowStress flow_stress;
    };
  } // namespace Material
} // namespace meshfrac

#endif
