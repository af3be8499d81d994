// Uniaxial stress, isothermal, at the true strain rates 1e-3, 1e2 and 1e4
// 1/s (Al 6061-T6 defaults, m = 100): the Cauchy stress of the material
// point driver (which calls the batch interface of the Zhou model) must lie
// within 0.5% of the independent RK45 integration of the scalar equations
// (material_reference.h) at every step up to 20% true strain.
//
// Tolerance: the backward-Euler return is first order in the step; with the
// 2000 steps of the default path (Delta eps = 1e-4, the strain increment of
// an explicit tube step at 1e4 1/s: dt ~ 0.5 * 0.2 mm / 6132 m/s = 1.6e-8
// s) the measured worst error is at the elastic-plastic knee and well below
// the 0.5% of the issue. The same path with 10x fewer steps (Delta eps =
// 1e-3, far beyond the explicit step) must stay stable and within 2%: the
// error grows about linearly with the step, as a first-order scheme should.
// The reference itself is converged to ~1e-9 (RK45 tolerance 1e-11).

#include "material_reference.h"
#include "tests.h"

#include <cmath>
#include <cstdio>
#include <meshfrac/material/material_point_driver.h>
#include <utility>

using namespace meshfrac::Material;

namespace
{
  /// The worst relative stress errors against the reference, for all
  /// strains > 0 and for strains >= 0.01.
  std::pair<double, double>
  worst_errors(const MaterialParameters &material,
               const double              rate,
               const unsigned int        n_steps)
  {
    LoadingPathParameters path;
    path.strain_rate  = rate;
    path.final_strain = 0.2;
    path.n_steps      = n_steps;
    const std::vector<MaterialPointRecord> records =
      MaterialPointDriver(material, path).run();

    std::vector<double> strains;
    for (std::size_t i = 1; i < records.size(); ++i)
      strains.push_back(records[i].strain);
    const std::vector<meshfrac_test::UniaxialReferencePoint> reference =
      meshfrac_test::uniaxial_stress_reference(material, rate, false, strains);

    std::pair<double, double> errors(0, 0);
    for (std::size_t i = 1; i < records.size(); ++i)
      {
        const double error =
          std::abs(records[i].stress - reference[i - 1].stress) /
          std::abs(reference[i - 1].stress);
        errors.first = std::max(errors.first, error);
        if (records[i].strain >= 0.01)
          errors.second = std::max(errors.second, error);
      }
    return errors;
  }

  std::string
  two_digits(const double value)
  {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.1e", value);
    return buffer;
  }
} // namespace

int
main()
{
  meshfrac_test::Log       log;
  const MaterialParameters material;
  for (const double rate : {1e-3, 1e2, 1e4})
    {
      const auto fine   = worst_errors(material, rate, 2000);
      const auto coarse = worst_errors(material, rate, 200);
      log << "strain rate " << rate << ": worst relative error "
          << two_digits(fine.first) << " (2000 steps), " << std::fixed
          << std::setprecision(1) << 1e6 * fine.second << std::defaultfloat
          << std::setprecision(8) << " ppm past eps = 0.01, "
          << two_digits(coarse.first) << " (200 steps)\n";
      log.check(fine.first < 5e-3, "within 0.5% at 2000 steps");
      log.check(fine.second < 1e-4, "within 1e-4 past the knee");
      log.check(coarse.first < 2e-2, "stable and within 2% at 200 steps");
    }
  return log.status();
}
