#ifndef meshfrac_material_power_law_flow_h
#define meshfrac_material_power_law_flow_h

#include <meshfrac/material/flow_stress.h>

namespace meshfrac
{
  namespace Material
  {
    /**
     * The thermo-viscoplastic power law of Zhou, Ravichandran and Rosakis
     * (1996),
     *
     *     epsbar_dot = epsdot0 (sigmabar / g(epsbar, T))^m,
     *
     * integrated by backward Euler (an implicit radial return on the power
     * law, doc/theory.md section 3.4): with x = Delta epsbar and the trial
     * equivalent stress sigmabar_tr,
     *
     *     sigmabar_tr - 3 G x = g(epsbar_n + x, T) (x / (epsdot0 dt))^(1/m).
     *
     * The inverted form on the right is well conditioned for any m: the
     * scheme is unconditionally stable at m = 100 and tends to the radial
     * return of RateIndependentFlow as m -> infinity. The equation is solved
     * by Newton's method on y = ln x, safeguarded by bisection, to a relative
     * accuracy of 1e-12 in x. A point whose flow is negligible (3 G x below
     * 1e-12 sigmabar_tr, as at most points in the elastic range) costs one
     * logarithm and one exponential.
     */
    class PowerLawFlow
    {
    public:
      /// Take the constants from @p parameters.
      explicit PowerLawFlow(const MaterialParameters &parameters);

      /**
       * The flow rule of one step of length dt: the law with ln(epsdot0 dt)
       * computed once for all the points of the step.
       */
      class Step
      {
      public:
        /// The step @p time_step of the law @p flow.
        Step(const PowerLawFlow &flow, double time_step);

        /**
         * The increment Delta epsbar of the step from the trial equivalent
         * (Kirchhoff) stress @p trial_stress; @p three_shear_modulus is 3 G,
         * @p equivalent_plastic_strain epsbar_n and @p temperature the
         * temperature of the step.
         */
        double
        plastic_strain_increment(double trial_stress,
                                 double three_shear_modulus,
                                 double equivalent_plastic_strain,
                                 double temperature) const;

      private:
        const PowerLawFlow &flow;
        /// Whether dt > 0 (no flow in a step of zero length).
        const bool has_length;
        /// ln(epsdot0 dt).
        const double log_reference_increment;
      };

      /// The flow rule of the step @p time_step.
      Step
      step(double time_step) const;

      /// The flow stress g.
      const FlowStress flow_stress;

    private:
      const double rate_sensitivity_exponent;
      const double reference_strain_rate;
    };
  } // namespace Material
} // namespace meshfrac

#endif
