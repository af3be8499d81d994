#include <algorithm>
#include <cmath>
#include <deal.II/base/exceptions.h>
#include <meshfrac/material/power_law_flow.h>

namespace meshfrac
{
  namespace Material
  {
    PowerLawFlow::PowerLawFlow(const MaterialParameters &parameters)
      : flow_stress(parameters)
      , rate_sensitivity_exponent(parameters.rate_sensitivity_exponent)
      , reference_strain_rate(parameters.reference_strain_rate)
    {
    }



    double
    PowerLawFlow::plastic_strain_increment(
      const double trial_stress,
      const double three_shear_modulus,
      const double equivalent_plastic_strain,
      const double temperature,
      const double time_step) const
    {
      if (!(trial_stress > 0) || !(time_step > 0))
        return 0;
      const double m        = rate_sensitivity_exponent;
      const double strength = flow_stress.softened_yield_stress(temperature);
      const double log_reference_increment =
        std::log(reference_strain_rate * time_step);

      // Two upper bounds of the root: the stress cannot become negative, and
      // since sigmabar <= sigmabar_tr and g >= g(epsbar_n), the flow is at
      // most the explicit (forward Euler) increment at the trial stress.
      const double g_old =
        strength * flow_stress.hardening_factor(equivalent_plastic_strain);
      const double log_upper =
        std::min(log_reference_increment + m * std::log(trial_stress / g_old),
                 std::log(trial_stress / three_shear_modulus));
      const double upper = std::exp(log_upper);
      if (three_shear_modulus * upper <= 1e-12 * trial_stress)
        return upper;

      // Newton on y = ln(Delta epsbar) from the upper bound, keeping a
      // bracket [lower, upper] of the root (the residual is positive at
      // Delta epsbar -> 0 and negative at the upper bound).
      double y = log_upper, lower = std::min(-745., log_upper - 1),
             higher = log_upper;
      for (unsigned int iteration = 0; iteration < 200; ++iteration)
        {
          const double increment  = std::exp(y);
          const double epsbar     = equivalent_plastic_strain + increment;
          const double overstress = strength *
                                    flow_stress.hardening_factor(epsbar) *
                                    std::exp((y - log_reference_increment) / m);
          const double residual =
            trial_stress - three_shear_modulus * increment - overstress;
          (residual > 0 ? lower : higher) = y;
          const double derivative =
            -three_shear_modulus * increment -
            overstress *
              (flow_stress.logarithmic_hardening_slope(epsbar) * increment +
               1 / m);
          double y_new = y - residual / derivative;
          if (!(y_new > lower && y_new < higher))
            y_new = 0.5 * (lower + higher);
          if (std::abs(y_new - y) <= 1e-12)
            return std::exp(y_new);
          y = y_new;
        }
      AssertThrow(false,
                  dealii::ExcMessage(
                    "The viscoplastic return mapping did not converge."));
      return std::exp(y);
    }
  } // namespace Material
} // namespace meshfrac
