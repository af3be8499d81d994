// The stabilised nodal integration (EFG/Integration = particles,
// Stabilisation factor 0.1) across a crack: a 45 x 20 x 20 mm box (cells,
// and the particle spacing, of h = 5 mm), elastic, cut through by a plane
// facet x = 4.5 h (between two layers of particles) added to the visibility
// after construction and rebuilt as the fracture model does
// (EFGExplicitSystem::rebuild_near()). Checks:
//
// - the rebuild is exact: the cut system's internal force of a smooth
//   field (bending) is bitwise that of a system built with the cut from the
//   start (the stabilisation's index and fits follow the shape table,
//   whose entries shift);
// - two rigid translations in opposite directions on the two sides (the
//   crack opens and slides): the stored (stabilisation) energy and the
//   force on every particle vanish to round-off. The MLS functions of each
//   side reproduce constants to round-off (an eps-sized error amplified by
//   their conditioning, 1e-13 here), so the stabilisation deviations z_J
//   are 1e-13 of the jump, the energy 1e-26 and the forces 1e-13 of those
//   of the same field without the cut (a jump that the fit penalises):
//   bounds 1e-20 and 1e-10 (observed 3e-24 and 4e-12). Without the
//   visibility-aware fit (the uncut body) neither would be small;
// - a different uniaxial stretch on each side (a linear field per side,
//   discontinuous at the cut): the stored energy is the closed form
//   M / 2 (eps_1^2 V_1 + eps_2^2 V_2) (the MLS gradient of a linear field is
//   exact over visible particles, the particle volumes of each side sum to
//   its volume, the stabilisation does not feel a linear field), within
//   1e-5 (the finite-strain kinematics of strains of 1e-6, as in
//   efg_nodal_stabilisation);
// - failed points: deactivating the points of the layer next to the cut
//   under the bending field keeps stored + separation energy (their stored
//   and stabilisation energies go to the separation energy) to 1e-12 (the
//   sums' round-off), and after the rebuild a uniform translation gives
//   zero forces (the diagonal of the stabilisation follows its zeroed
//   coefficients: a stale diagonal would leave forces c u on the
//   particles of their supports), within 1e-10 of the forces of the
//   opposite translations on the uncut body.
// Same output on 1 and 2 ranks.

#include "efg_system_test_tools.h"
#include "tests.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>

using namespace dealii;
using namespace meshfrac;

namespace
{
  using Field = std::function<Tensor<1, 3>(const Point<3> &)>;
  using TimeIntegration::DistributedVector;

  constexpr double h = 0.005, L = 9 * h, c = 4 * h, x_cut = 4.5 * h;

  /// Add the plane x = x_cut (beyond the box) to @p visibility; returns its
  /// bounding box.
  BoundingBox<3>
  add_cut(EFG::Visibility<3> &visibility)
  {
    const Point<3> p0(x_cut, -h, -h), p1(x_cut, c + h, -h),
      p2(x_cut, c + h, c + h), p3(x_cut, -h, c + h);
    BoundingBox<3> box = visibility.add_facet({{p0, p1, p2}});
    box.merge_with(visibility.add_facet({{p0, p2, p3}}));
    return box;
  }

  /// How a body is cut.
  enum class Cut
  {
    none,
    /// After construction, by rebuild_near() (as a crack).
    later,
    /// Built with the cut.
    from_start
  };

  /// A system and its visibility.
  struct Body
  {
    EFG::Visibility<3>                           visibility;
    std::unique_ptr<EFGSolid::EFGExplicitSystem> system;
  };

  /**
   * A new body (a new system for every field: the elastic model is
   * hypoelastic, its stress follows the history of the fields) on @p tria
   * with nodal integration, cut as @p cut. Collective.
   */
  std::unique_ptr<Body>
  make_body(const parallel::distributed::Triangulation<3> &tria, const Cut cut)
  {
    EFG::EFGParameters efg;
    efg.integration          = EFG::EFGParameters::Integration::particles;
    efg.stabilisation_factor = 0.1;
    auto body                = std::make_unique<Body>();
    if (cut == Cut::from_start)
      add_cut(body->visibility);
    body->system =
      meshfrac_test::make_elastic_system(tria, efg, &body->visibility);
    if (cut == Cut::later)
      body->system->rebuild_near({add_cut(body->visibility)}, 0);
    return body;
  }

  /// The system's internal force of the coefficients @p field (with
  /// compute_forces(), which also sets the displacement that
  /// state_energy() reads). Collective.
  DistributedVector
  internal_force(EFGSolid::EFGExplicitSystem &system, const Field &field)
  {
    DistributedVector u, v, f_int, f_ext;
    for (auto *vector : {&u, &v, &f_int, &f_ext})
      system.initialize_vector(*vector);
    meshfrac_test::set_field(system, u, field);
    double plastic = 0;
    system.compute_forces(0, 1e-7, u, v, f_int, f_ext, plastic);
    return f_int;
  }

  /// Stored plus separation energy of the system's state. Collective.
  double
  total_energy(const EFGSolid::EFGExplicitSystem &system)
  {
    const TimeIntegration::StateEnergy e = system.state_energy();
    return e.stored + e.separation;
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;
  log << std::scientific << std::setprecision(1);

  parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
  GridGenerator::subdivided_hyper_rectangle(tria,
                                            {9, 4, 4},
                                            Point<3>(0, 0, 0),
                                            Point<3>(L, c, c));
  // Fresh bodies for every field (make_body()).
  const auto body = [&tria](const Cut cut) { return make_body(tria, cut); };

  const double k       = 1e-4;
  const Field  bending = [k](const Point<3> &x) {
    return Tensor<1, 3>(
      {-k * x[0] * (x[2] - 0.5 * c), 0., 0.5 * k * x[0] * x[0]});
  };
  const auto        cut = body(Cut::later), built = body(Cut::from_start);
  DistributedVector difference = internal_force(*cut->system, bending);
  difference -= internal_force(*built->system, bending);
  log.check(difference.linfty_norm() == 0 &&
              total_energy(*cut->system) == total_energy(*built->system),
            "cut by rebuild_near() = built with the cut (bitwise)");

  const Tensor<1, 3> d({1e-6, 2e-6, -1e-6});
  const Field        translations = [d](const Point<3> &x) {
    return x[0] < x_cut ? d : -d;
  };
  double f_uncut, E_uncut, f_cut, E_cut;
  {
    const auto uncut = body(Cut::none), cut = body(Cut::later);
    f_uncut = internal_force(*uncut->system, translations).linfty_norm();
    E_uncut = total_energy(*uncut->system);
    f_cut   = internal_force(*cut->system, translations).linfty_norm();
    E_cut   = total_energy(*cut->system);
  }
  log << "opposite translations: uncut body energy " << E_uncut
      << " J, largest force " << f_uncut << " N\n";
  // Round-off: to stdout only (it may differ between 1 and 2 ranks).
  std::cout << "cut: energy / uncut " << E_cut / E_uncut
            << ", largest force / uncut " << f_cut / f_uncut << '\n';
  log.check(E_uncut > 0 && f_uncut > 0,
            "the uncut body's stabilisation feels the jump");
  log.check(E_cut <= 1e-20 * E_uncut,
            "cut: the stabilisation energy vanishes to round-off");
  log.check(f_cut <= 1e-10 * f_uncut,
            "cut: the force on every particle vanishes to round-off");

  const double eps_1 = 1e-6, eps_2 = -2e-6;
  const Field  stretches = [=](const Point<3> &x) {
    return Tensor<1, 3>(
      {x[0] < x_cut ? eps_1 * x[0] : eps_2 * (x[0] - L), 0., 0.});
  };
  const double E = 69e9, nu = 0.33, area = c * c;
  const double M = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
  const double exact =
    0.5 * M * (eps_1 * eps_1 * x_cut + eps_2 * eps_2 * (L - x_cut)) * area;
  const auto stretched_cut = body(Cut::later), stretched = body(Cut::none);
  internal_force(*stretched_cut->system, stretches);
  internal_force(*stretched->system, stretches);
  const double W_cut = total_energy(*stretched_cut->system);
  log << std::fixed << std::setprecision(4)
      << "a stretch per side: W / W_exact cut " << W_cut / exact << ", uncut "
      << total_energy(*stretched->system) / exact << '\n';
  log.check(std::abs(W_cut / exact - 1) < 1e-5,
            "cut: the stored energy is that of the two stretched parts");

  // The points of the layer x = 4 h next to the cut fail.
  const auto fail_layer = [](EFGSolid::EFGExplicitSystem &system) {
    unsigned int n_failed = 0;
    for (unsigned int q = 0; q < system.n_local_points(); ++q)
      if (std::abs(system.reference_point(q)[0] - 4 * h) < 1e-3 * h)
        {
          system.deactivate(q);
          ++n_failed;
        }
    system.rebuild_near({}, 0);
    return Utilities::MPI::sum(n_failed, MPI_COMM_WORLD);
  };
  const auto failing = body(Cut::later);
  internal_force(*failing->system, bending);
  const double       before   = total_energy(*failing->system);
  const unsigned int n_failed = fail_layer(*failing->system);
  const double       after    = total_energy(*failing->system);
  log << "deactivated " << n_failed << " points\n";
  log.check(n_failed == 25 && std::abs(after - before) <= 1e-12 * before,
            "failed points: stored + separation energy is kept");
  const auto  translated = body(Cut::later);
  const Field uniform    = [d](const Point<3> &) { return d; };
  fail_layer(*translated->system);
  log.check(internal_force(*translated->system, uniform).linfty_norm() <=
              1e-10 * f_uncut,
            "failed points: a uniform translation gives no force");
  return log.status();
}
