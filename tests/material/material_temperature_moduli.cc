// Temperature-dependent elasticity (paper eq. 18) and the wave speed of the
// stable time step.
//
// A point that starts at T0 + 100 K is stretched in uniaxial stress to a
// true strain of 1e-4 (elastic: with m = 100 the flow rate there is
// (7 MPa / 215 MPa)^100 epsdot0, nil). In uniaxial stress the Jaumann
// hypoelastic law gives tau_11 = E(T) eps and ln J = (1 - 2 nu(T)) eps
// exactly for a constant T, so the Kirchhoff slope tau_11 / eps is E(T) =
// 69e9 - 1.6e6 100 - 1e5 100^2 = 67.84 GPa and (1 - ln J / eps) / 2 is
// nu(T) = 0.335. Tolerance 1e-8: the Hughes-Winget strain increment
// 2 tanh(Delta eps / 2) differs from Delta eps by Delta eps^3 / 12 = 1e-20,
// the iteration for zero lateral stress converges to 1e-12 E0 (7e-3 Pa
// against 6.8 MPa, 1e-9).
//
// The dilatational wave speed sqrt(E (1 - nu) / (rho (1 + nu) (1 - 2 nu)))
// is 6132 m/s at T0 (doc/theory.md section 3.5) and follows E(T), nu(T):
// checked to 1e-12 against the formula evaluated here, and to 0.5 m/s
// against the value of doc/theory.md section 3.5.

#include "tests.h"

#include <cmath>
#include <meshfrac/material/material_point_driver.h>

using namespace meshfrac::Material;

namespace
{
  double
  wave_speed(const double E, const double nu, const double rho)
  {
    return std::sqrt(E * (1 - nu) / (rho * (1 + nu) * (1 - 2 * nu)));
  }
} // namespace

int
main()
{
  meshfrac_test::Log log;
  log << std::setprecision(10);

  for (const std::string model : {"elastic", "Zhou viscoplastic"})
    {
      MaterialParameters material;
      material.model = MaterialParameters::model_names().parse(model);
      material.initial_temperature = material.reference_temperature + 100;
      LoadingPathParameters path;
      path.strain_rate  = 1;
      path.final_strain = 1e-4;
      path.n_steps      = 10;
      const MaterialPointRecord end =
        MaterialPointDriver(material, path).run().back();

      const double E  = end.stress * end.volume_ratio / end.strain;
      const double nu = (1 - std::log(end.volume_ratio) / end.strain) / 2;
      log << model << " at T0 + 100 K: slope " << E / 1e9
          << " GPa, Poisson's ratio " << nu << '\n';
      log.check(std::abs(E / 67.84e9 - 1) < 1e-8, "slope = E(T0 + 100 K)");
      log.check(std::abs(nu - 0.335) < 1e-8, "nu(T0 + 100 K)");
    }

  const MaterialParameters             material;
  const std::unique_ptr<MaterialModel> model = create_material_model(material);
  const double                         c0 =
    model->dilatational_wave_speed(material.reference_temperature);
  const double c100 =
    model->dilatational_wave_speed(material.reference_temperature + 100);
  log << "dilatational wave speed " << c0 << " m/s at T0, " << c100
      << " m/s at T0 + 100 K\n";
  log.check(std::abs(c0 - 6132) < 0.5, "c_d(T0) = 6132 m/s");
  log.check(std::abs(c100 / wave_speed(67.84e9, 0.335, 2719) - 1) < 1e-12,
            "c_d(T0 + 100 K) from E(T), nu(T)");

  MaterialPointState hot = model->initial_state();
  hot.temperature += 100;
  const MaterialPointState states[2] = {model->initial_state(), hot};
  log.check(model->max_dilatational_wave_speed({states, 2}) ==
              std::max(c0, c100),
            "largest wave speed of a batch");
  return log.status();
}
