#include <cmath>
#include <deal.II/base/exceptions.h>
#include <meshfrac/material/rate_independent_flow.h>

namespace meshfrac
{
  namespace Material
  {
    RateIndependentFlow::RateIndependentFlow(
      const MaterialParameters &parameters)
      : flow_stress(parameters)
    {
    }



    double
    RateIndependentFlow::plastic_strain_increment(
      const double trial_stress,
      const double three_shear_modulus,
      const double equivalent_plastic_strain,
      const double temperature) const
    {
      const double strength = flow_stress.softened_yield_stress(temperature);
      if (trial_stress <=
          strength * flow_stress.hardening_factor(equivalent_plastic_strain))
        return 0;

      double increment = 0;
      for (unsigned int iteration = 0; iteration < 50; ++iteration)
        {
          const double epsbar = equivalent_plastic_strain + increment;
          const double g      = strength * flow_stress.hardening_factor(epsbar);
          const double residual =
            trial_stress - three_shear_modulus * increment - g;
          if (std::abs(residual) <= 1e-13 * trial_stress)
            return increment;
          increment +=
            residual / (three_shear_modulus +
                        g * flow_stress.logarithmic_hardening_slope(epsbar));
        }
      AssertThrow(false,
                  dealii::ExcMessage(
                    "The rate-independent return mapping did not converge."));
      return increment;
    }
  } // namespace Material
} // namespace meshfrac
