// A rigid motion produces no stress (issue 4): the coefficients of a rigid
// translation plus a rotation by 30 degrees about the z axis, reached in
// 10 increments, given to EFGExplicitSystem::compute_forces on a 10 x 4 x 4
// cell box with the elastic model. The MLS functions reproduce linear
// fields, so F = R at every quadrature point (to round-off), and the
// Hughes-Winget increment of a rotation is skew (the Cayley transform):
// the stress stays zero. Criterion: |f_int| below 1e-8 of |f_int| of a
// uniform stretch of 1e-3 - a rotation acting like a strain of at most
// 1e-11. Round-off in F is ~1e-14 (linear reproduction at rcond ~1e-2), so
// 1e-8 is loose enough for any cloud and tight enough to catch a
// small-strain shortcut (which would give a strain of ~0.13 here).
// Same output on 1 and 2 ranks.

#include "tests.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <meshfrac/loading/pressure_history.h>
#include <meshfrac/material/material_model.h>
#include <meshfrac/solvers/efg_explicit_system.h>

using namespace dealii;
using namespace meshfrac;

namespace
{
  /// No load.
  class NoPressure : public Loading::PressureHistory
  {
  public:
    double
    pressure(double, double) const override
    {
      return 0;
    }
  };

  /// Set the coefficients of the owned particles to the linear field @p u.
  template <typename Field>
  void
  set_field(const Solvers::EFGExplicitSystem &system,
            Solvers::DistributedVector       &vector,
            const Field                      &u)
  {
    const auto &particles = system.particles();
    for (unsigned int i = 0; i < particles.n_locally_owned(); ++i)
      {
        const Tensor<1, 3> value = u(particles.position(i));
        for (unsigned int c = 0; c < 3; ++c)
          vector[particles.dof(i, c)] = value[c];
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;

  parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
  GridGenerator::subdivided_hyper_rectangle(tria,
                                            {10, 4, 4},
                                            Point<3>(0, 0, 0),
                                            Point<3>(0.05, 0.02, 0.02));
  Material::MaterialParameters material;
  material.model = "elastic";
  EFG::EFGParameters efg;
  const auto         make_system = [&]() {
    return std::make_unique<Solvers::EFGExplicitSystem>(
      tria,
      efg,
      nullptr,
      Material::create_material_model(material),
      std::make_unique<NoPressure>(),
      false,
      0.05);
  };
  auto                       rotated = make_system();
  Solvers::DistributedVector u, v, f_int, f_ext;
  for (auto *vector : {&u, &v, &f_int, &f_ext})
    rotated->initialize_vector(*vector);
  double plastic = 0;

  const double       angle = 30 * M_PI / 180;
  const unsigned int n     = 10;
  for (unsigned int k = 0; k <= n; ++k)
    {
      const double a = angle * k / n;
      set_field(*rotated, u, [&](const Point<3> &x) {
        Tensor<1, 3> d;
        d[0] = std::cos(a) * x[0] - std::sin(a) * x[1] - x[0] + 0.01;
        d[1] = std::sin(a) * x[0] + std::cos(a) * x[1] - x[1] - 0.02;
        d[2] = 0.005;
        return d;
      });
      rotated->compute_forces(
        k * 1e-6, k ? 1e-6 : 0., u, v, f_int, f_ext, plastic);
    }
  const double rotation_force = f_int.l2_norm();

  auto stretched = make_system();
  set_field(*stretched, u, [](const Point<3> &x) {
    Tensor<1, 3> d;
    d[0] = 1e-3 * x[0];
    return d;
  });
  stretched->compute_forces(0, 1e-6, u, v, f_int, f_ext, plastic);
  const double stretch_force = f_int.l2_norm();

  const double ratio = rotation_force / stretch_force;
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << "|f_int| after the rotation " << rotation_force
              << " N, of a 1e-3 stretch " << stretch_force << " N, ratio "
              << ratio << '\n';
  log << "rotation by 30 degrees in " << n
      << " increments: |f_int| / |f_int(stretch 1e-3)| < 1e-8: "
      << (ratio < 1e-8 ? "yes" : "no") << '\n';
  log.check(ratio < 1e-8, "a rigid motion produces no stress");
  return log.status();
}
