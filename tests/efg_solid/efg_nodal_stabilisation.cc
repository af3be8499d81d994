// Nodal integration (EFG/Integration = particles) and its stabilisation,
// from the energies W = u . f_int(u) / 2 of two small displacement fields
// on a 50 x 20 x 20 mm box (cells of c / n, n = 4 and 8 through the
// thickness c = 20 mm, particles on the vertices), elastic, against the
// closed forms (both fields are uniaxial strain, W = M/2 int eps_xx^2 dV):
//
// - uniform stretch 1e-6: the MLS gradient at the particles is exact and
//   the particle volumes sum to the box volume, so nodal integration gives
//   the energy of the Gauss points to round-off (1e-9); the stabilisation
//   penalises only the deviation of the coefficients from the linear fit,
//   which is zero. Against the closed form 1e-5 (the strain of 1e-6 is
//   treated with the finite-strain kinematics);
// - pure bending u_x = -k x (z - c/2), u_z = k x^2 / 2: the linear MLS
//   basis does not reproduce it, and one point per particle integrates it
//   with an O(h^2) error: the magnitude of the stabilised nodal energy
//   error falls like h^2 (ratio of the magnitudes below 0.35 on halving h,
//   0.25 expected), and so does the energy the stabilisation adds
//   (z_J = O(k h^2): alpha h^2 / c^2 relative). The ratios are of
//   magnitudes, so an error that changes sign and grows fails; a NaN
//   fails every comparison.
//   The Gauss-point values are printed for comparison.
// The stabilisation runs over the default 12 nearest particles of each
// support (EFG/Stabilisation neighbours) and over the whole support: both
// pass the same checks.
// Same output on 1 and 2 ranks.

#include "efg_system_test_tools.h"
#include "tests.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <functional>
#include <iomanip>
#include <meshfrac/material/material_model.h>
#include <tuple>

using namespace dealii;
using namespace meshfrac;

namespace
{
  using Field = std::function<Tensor<1, 3>(const Point<3> &)>;

  /// u . f_int(u) / 2 of the coefficients @p field. Collective.
  double
  energy(const parallel::distributed::Triangulation<3> &tria,
         const std::string                             &integration,
         const double                                   stabilisation,
         const Field                                   &field,
         const unsigned int                             neighbours =
           EFG::EFGParameters().stabilisation_neighbours)
  {
    EFG::EFGParameters efg;
    efg.integration =
      meshfrac::EFG::EFGParameters::integration_names().parse(integration);
    efg.stabilisation_factor     = stabilisation;
    efg.stabilisation_neighbours = neighbours;
    const auto system = meshfrac_test::make_elastic_system(tria, efg);
    TimeIntegration::DistributedVector u, v, f_int, f_ext;
    for (auto *vector : {&u, &v, &f_int, &f_ext})
      system->initialize_vector(*vector);
    meshfrac_test::set_field(*system, u, field);
    double plastic = 0;
    system->compute_forces(0, 1e-7, u, v, f_int, f_ext, plastic);
    return 0.5 * (u * f_int);
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;

  // The box 50 x 20 x 20 mm with a thickness c = 20 mm in z.
  const double L = 0.05, c = 0.02;
  const Field  stretch = [](const Point<3> &x) {
    Tensor<1, 3> u;
    u[0] = 1e-6 * x[0];
    return u;
  };
  const double k       = 1e-4;
  const Field  bending = [k, c](const Point<3> &x) {
    Tensor<1, 3> u;
    u[0] = -k * x[0] * (x[2] - 0.5 * c);
    u[2] = 0.5 * k * x[0] * x[0];
    return u;
  };
  // Closed forms: both fields are uniaxial strain eps_xx, W = M / 2 int
  // eps_xx^2 dV with the P-wave modulus M = E (1 - nu) / ((1 + nu)(1 - 2 nu)).
  const double E = 69e9, nu = 0.33, volume = L * c * c;
  const double M             = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
  const double exact_stretch = 0.5 * M * 1e-12 * volume;
  const double exact_bending = 0.5 * M * k * k * volume * c * c / 12;

  log << std::fixed << std::setprecision(4);
  std::vector<double> added, error, error_whole;
  for (const unsigned int n : {4u, 8u})
    {
      parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
      GridGenerator::subdivided_hyper_rectangle(tria,
                                                {5 * n / 2, n, n},
                                                Point<3>(0, 0, 0),
                                                Point<3>(L, c, c));
      log << n << " cells through the thickness:\n";
      std::array<double, 4> W{};
      for (const auto &[name, field, exact] :
           {std::make_tuple("uniform stretch", stretch, exact_stretch),
            std::make_tuple("bending", bending, exact_bending)})
        {
          W = {{energy(tria, "cell Gauss", 0, field) / exact,
                energy(tria, "particles", 0, field) / exact,
                energy(tria, "particles", 0.1, field) / exact,
                energy(tria, "particles", 0.1, field, 0) / exact}};
          log << "  " << name << ": W / W_exact Gauss " << W[0] << ", nodal "
              << W[1] << ", nodal stabilised " << W[2]
              << " (over the whole support " << W[3] << ")\n";
          if (exact == exact_stretch)
            log.check(std::abs(W[0] - 1) < 1e-5 &&
                        std::abs(W[1] / W[0] - 1) < 1e-9 &&
                        std::abs(W[2] / W[0] - 1) < 1e-9 &&
                        std::abs(W[3] / W[0] - 1) < 1e-9,
                      "both integrations are exact for a linear field, the "
                      "stabilisation does not feel it");
        }
      // W holds the bending ratios now.
      added.push_back(W[2] - W[1]);
      error.push_back(W[2] - 1);
      error_whole.push_back(W[3] - 1);
    }
  // Ratios of magnitudes: |e(h/2)| / |e(h)|.
  const auto ratio = [](const std::vector<double> &e) {
    return std::abs(e[1]) / std::abs(e[0]);
  };
  log << "stabilised nodal bending energy error: " << error[0] << ", "
      << error[1] << " (ratio of magnitudes " << ratio(error) << ")\n";
  log.check(ratio(error) < 0.35,
            "the stabilised nodal bending energy converges like h^2");
  log << "the same, stabilisation over the whole support: " << error_whole[0]
      << ", " << error_whole[1] << " (ratio of magnitudes "
      << ratio(error_whole) << ")\n";
  log.check(ratio(error_whole) < 0.35, "over the whole support too");
  log << "stabilisation energy in bending / W_exact: " << added[0] << ", "
      << added[1] << " (ratio of magnitudes " << ratio(added) << ")\n";
  log.check(ratio(added) < 0.35,
            "the stabilisation energy of a bending field falls like h^2");
  return log.status();
}
