#ifndef meshfrac_tests_material_reference_h
#define meshfrac_tests_material_reference_h

// An independent reference for the material tests: the scalar equations of the
// Zhou model in uniaxial stress at a constant true strain rate (doc/theory.md
// sections 3.1 and 3.2), written out again here (they do not call the library's
// model) and integrated by an adaptive Dormand-Prince RK45 method with a tight
// tolerance.
//
// In uniaxial stress along e1 without spin, W = 0, tau = diag(tau, 0, 0),
// sigmabar = tau, D_vp,11 = epsbar_dot, and the lateral condition
// tau_22 = tau_33 = 0 gives, with the true strain eps as the independent
// variable (d/d eps = (1/epsdot) d/dt):
//
//     epsbar' = (epsdot0/epsdot) (tau/g(epsbar, T))^m
//     T'      = beta tau epsbar' / (rho0 c_p)          (beta = 0: isothermal)
//     tau'    = E(T) (1 - epsbar' - alpha(T) T')
//     (ln J)' = (1 - 2 nu(T)) tau'/E(T) + 3 alpha(T) T'
//
// and the Cauchy stress sigma = tau / J.

#include <algorithm>
#include <array>
#include <cmath>
#include <meshfrac/material/material_parameters.h>
#include <vector>

namespace meshfrac_test
{
  /// The reference solution at one strain.
  struct UniaxialReferencePoint
  {
    double stress;
    double equivalent_plastic_strain;
    double temperature;
  };

  /// g(epsbar, T) of the Zhou model, written out from doc/theory.md
  /// section 3.2.
  inline double
  flow_stress(const meshfrac::Material::MaterialParameters &p,
              const double                                  epsbar,
              const double                                  temperature)
  {
    const double dT = temperature - p.reference_temperature;
    return (p.yield_stress - p.yield_stress_quadratic_coefficient * dT * dT) *
           std::pow(1 + epsbar / p.reference_strain,
                    p.strain_hardening_exponent) *
           (1 - p.thermal_softening_delta *
                  (std::exp(dT / p.thermal_softening_kappa) - 1));
  }



  /**
   * Linear interpolation of value(record) at the equivalent plastic strain
   * @p epsbar in a history whose plastic strain increases.
   */
  template <typename Record, typename Value>
  double
  at_plastic_strain(const std::vector<Record> &records,
                    const double               epsbar,
                    const Value               &value)
  {
    for (std::size_t i = 1; i < records.size(); ++i)
      if (records[i].equivalent_plastic_strain >= epsbar)
        {
          const double e0 = records[i - 1].equivalent_plastic_strain,
                       e1 = records[i].equivalent_plastic_strain;
          const double w  = (epsbar - e0) / (e1 - e0);
          return (1 - w) * value(records[i - 1]) + w * value(records[i]);
        }
    return value(records.back());
  }



  /// The reference at each of the increasing @p strains (the first > 0).
  inline std::vector<UniaxialReferencePoint>
  uniaxial_stress_reference(const meshfrac::Material::MaterialParameters &p,
                            const double               strain_rate,
                            const bool                 adiabatic,
                            const std::vector<double> &strains)
  {
    using State       = std::array<double, 4>; // tau, epsbar, T, ln J
    const double beta = adiabatic ? p.taylor_quinney_coefficient : 0.;
    const auto   rhs  = [&](const State &y) {
      const double dT = y[2] - p.reference_temperature;
      const double E  = p.youngs_modulus -
                       p.youngs_modulus_linear_coefficient * dT -
                       p.youngs_modulus_quadratic_coefficient * dT * dT;
      const double nu = p.poissons_ratio + p.poissons_ratio_coefficient * dT;
      const double alpha =
        p.thermal_expansion + p.thermal_expansion_coefficient * dT;
      const double g = flow_stress(p, y[1], y[2]);
      const double plastic =
        y[0] > 0 ? p.reference_strain_rate / strain_rate *
                     std::pow(y[0] / g, p.rate_sensitivity_exponent) :
                      0.;
      const double heating =
        beta * y[0] * plastic / (p.density * p.specific_heat);
      const double tau = E * (1 - plastic - alpha * heating);
      return State{
        {tau, plastic, heating, (1 - 2 * nu) * tau / E + 3 * alpha * heating}};
    };

    // Dormand-Prince 5(4) coefficients.
    static const double a[7][6] = {
      {},
      {1. / 5},
      {3. / 40, 9. / 40},
      {44. / 45, -56. / 15, 32. / 9},
      {19372. / 6561, -25360. / 2187, 64448. / 6561, -212. / 729},
      {9017. / 3168, -355. / 33, 46732. / 5247, 49. / 176, -5103. / 18656},
      {35. / 384, 0, 500. / 1113, 125. / 192, -2187. / 6784, 11. / 84}};
    static const double error_weights[7] = {71. / 57600,
                                            0,
                                            -71. / 16695,
                                            71. / 1920,
                                            -17253. / 339200,
                                            22. / 525,
                                            -1. / 40};
    // Relative tolerance per step, and the scale of each component.
    const double tolerance = 1e-11;
    const State  scale     = {{p.yield_stress, 1e-3, 1., 1e-3}};

    State                               y = {{0, 0, p.initial_temperature, 0}};
    double                              x = 0, h = 1e-7;
    std::vector<UniaxialReferencePoint> result;
    for (const double target : strains)
      {
        while (x < target)
          {
            h = std::min(h, target - x);
            std::array<State, 7> k;
            for (unsigned int s = 0; s < 7; ++s)
              {
                State z = y;
                for (unsigned int j = 0; j < s; ++j)
                  for (unsigned int c = 0; c < 4; ++c)
                    z[c] += h * a[s][j] * k[j][c];
                k[s] = rhs(z);
              }
            State  next  = y;
            double error = 0;
            for (unsigned int c = 0; c < 4; ++c)
              {
                double e = 0;
                for (unsigned int s = 0; s < 7; ++s)
                  {
                    next[c] += s < 6 ? h * a[6][s] * k[s][c] : 0.;
                    e += h * error_weights[s] * k[s][c];
                  }
                // A stage that overflows the power law rejects the step.
                const double relative = std::abs(e) / scale[c];
                error =
                  std::isfinite(relative) ? std::max(error, relative) : 1e300;
              }
            if (error <= tolerance)
              {
                x += h;
                y = next;
              }
            h *= std::clamp(0.9 * std::pow(tolerance / std::max(error, 1e-300),
                                           0.2),
                            0.2,
                            5.);
          }
        result.push_back({y[0] / std::exp(y[3]), y[1], y[2]});
      }
    return result;
  }
} // namespace meshfrac_test

#endif
