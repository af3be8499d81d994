// Rate sensitivity of the Zhou model and its rate-independent limit, in
// isothermal uniaxial stress to 20% true strain.
//
// 1. In steady plastic flow sigmabar = g(epsbar, T) (epsbar_dot /
//    epsdot0)^(1/m), so at equal epsbar the flow stresses at two strain
//    rates differ by the factor (rate ratio)^(1/m): for 1 and 1e4 1/s and
//    m = 100, 1e4^0.01 = 1.0964782. The ratio of the Kirchhoff stresses
//    (Cauchy times J, which removes the elastic volume change) at epsbar =
//    0.1 is compared. Tolerance 1e-5: the plastic rate differs from the
//    applied rate by the elastic part, epsbar_dot = epsdot (1 - tau'/E),
//    tau'/E ~ 0.004, and that fraction differs between the two rates by
//    ~4e-4, which changes the ratio by ~4e-4 / m = 4e-6; the interpolation
//    in epsbar between steps is exact to ~1e-8.
// 2. As m grows the model tends to rate-independent J2 plasticity: at 1e4
//    1/s with m = 1e5 the flow stress exceeds the J2 model's (same g) by
//    (1e4/1e-3)^(1e-5) - 1 = 1.6e-4; checked to 2e-5 (the same
//    arguments as above).
// 3. The J2 model itself flows at tau = g(epsbar) (the test evaluates g from
//    the formula of doc/theory.md section 3.2): to 1e-9, the accuracy of
//    its return.

#include "material_reference.h"
#include "tests.h"

#include <cmath>
#include <meshfrac/material/material_point_driver.h>

using namespace meshfrac::Material;

namespace
{
  std::vector<MaterialPointRecord>
  uniaxial_stress(const MaterialParameters &material, const double rate)
  {
    LoadingPathParameters path;
    path.strain_rate = rate;
    return MaterialPointDriver(material, path).run();
  }

  /// The Kirchhoff axial stress at epsbar = 0.1.
  double
  flow_stress_at_10_percent(const std::vector<MaterialPointRecord> &records)
  {
    return meshfrac_test::at_plastic_strain(records,
                                            0.1,
                                            [](const MaterialPointRecord &r) {
                                              return r.stress * r.volume_ratio;
                                            });
  }
} // namespace

int
main()
{
  meshfrac_test::Log log;
  log << std::setprecision(7);

  MaterialParameters zhou;
  const double ratio = flow_stress_at_10_percent(uniaxial_stress(zhou, 1e4)) /
                       flow_stress_at_10_percent(uniaxial_stress(zhou, 1));
  const double expected = std::pow(1e4, 1 / zhou.rate_sensitivity_exponent);
  log << "flow stress ratio 1e4 / 1 1/s at epsbar = 0.1: " << ratio
      << ", (rate ratio)^(1/m) = " << expected << '\n';
  log.check(std::abs(ratio - expected) < 1e-5, "rate sensitivity");

  MaterialParameters j2 = zhou;
  j2.model = meshfrac::Material::MaterialParameters::Model::rate_independent_j2;
  const std::vector<MaterialPointRecord> j2_records = uniaxial_stress(j2, 1e4);
  const double j2_stress = flow_stress_at_10_percent(j2_records);

  MaterialParameters stiff        = zhou;
  stiff.rate_sensitivity_exponent = 1e5;
  const double limit_ratio =
    flow_stress_at_10_percent(uniaxial_stress(stiff, 1e4)) / j2_stress;
  const double limit_expected = std::pow(1e4 / stiff.reference_strain_rate,
                                         1 / stiff.rate_sensitivity_exponent);
  log << "Zhou (m = 1e5) / J2 at 1e4 1/s: " << limit_ratio << ", expected "
      << limit_expected << '\n';
  log.check(std::abs(limit_ratio - limit_expected) < 2e-5,
            "rate-independent limit");

  double worst = 0;
  for (const MaterialPointRecord &r : j2_records)
    if (r.equivalent_plastic_strain > 0)
      worst =
        std::max(worst,
                 std::abs(r.stress * r.volume_ratio /
                            meshfrac_test::flow_stress(
                              j2, r.equivalent_plastic_strain, r.temperature) -
                          1));
  log.check(worst < 1e-9, "J2 flows at tau = g(epsbar)");
  return log.status();
}
