#include <algorithm>
#include <cmath>
#include <meshfrac/material/flow_stress.h>

namespace meshfrac
{
  namespace Material
  {
    namespace
    {
      /// Lower bound of the temperature part of g as a fraction of sigma0.
      constexpr double minimum_strength_fraction = 1e-3;
    } // namespace



    FlowStress::FlowStress(const MaterialParameters &parameters)
      : yield_stress(parameters.yield_stress)
      , yield_stress_quadratic(parameters.yield_stress_quadratic_coefficient)
      , reference_strain(parameters.reference_strain)
      , hardening_exponent(parameters.strain_hardening_exponent)
      , softening_delta(parameters.thermal_softening_delta)
      , softening_kappa(parameters.thermal_softening_kappa)
      , reference_temperature(parameters.reference_temperature)
      , reference_softened_yield_stress(
          softened_yield_stress_formula(reference_temperature))
    {
    }



    double
    FlowStress::softened_yield_stress(const double temperature) const
    {
      return temperature == reference_temperature ?
               reference_softened_yield_stress :
               softened_yield_stress_formula(temperature);
    }



    double
    FlowStress::softened_yield_stress_formula(const double temperature) const
    {
      const double dT       = temperature - reference_temperature;
      const double sigma0_T = yield_stress - yield_stress_quadratic * dT * dT;
      const double softening =
        1 - softening_delta * (std::exp(dT / softening_kappa) - 1);
      return std::max(std::max(sigma0_T, 0.) * std::max(softening, 0.),
                      minimum_strength_fraction * yield_stress);
    }



    double
    FlowStress::hardening_factor(const double equivalent_plastic_strain) const
    {
      // pow(1, N) = 1 exactly: skip the call for the points whose plastic
      // strain is below round-off of eps0 (most of them, most of the time).
      const double base = 1 + equivalent_plastic_strain / reference_strain;
      return base == 1 ? 1. : std::pow(base, hardening_exponent);
    }



    double
    FlowStress::logarithmic_hardening_slope(
      const double equivalent_plastic_strain) const
    {
      return hardening_exponent /
             (reference_strain + equivalent_plastic_strain);
    }



    double
    FlowStress::operator()(const double equivalent_plastic_strain,
                           const double temperature) const
    {
      return softened_yield_stress(temperature) *
             hardening_factor(equivalent_plastic_strain);
    }
  } // namespace Material
} // namespace meshfrac
