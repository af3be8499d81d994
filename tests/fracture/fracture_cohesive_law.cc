// The cohesive law of broken bonds (Fracture::CohesiveBonds, Fracture
// energy > 0): one bond between two particles, broken at length L along a
// direction e that no axis singles out, at the angle with cosine c = 0.6 to
// the crack's normal, stretched along a prescribed path that loads,
// unloads, closes past zero, reloads beyond its largest opening and opens
// until spent. For area a, critical stress sigma_c and fracture energy G_c
// (delta_c = 2 G_c / sigma_c) and the opening delta = s / c that the
// stretch s stands for, the closed forms are
//
// - force on the first particle: +a t e (towards the other; the internal
//   force is -a t e), on the other the opposite, with
//   t = sigma_c (1 - delta_max / delta_c) min(delta / delta_max, 1) for
//   delta > 0 and 0 in compression;
// - dissipated energy a c sigma_c delta_max / 2, and a c G_c once spent
//   (the bonds across a unit area have sum a c = 1: G_c per unit area); the
//   work of the force along the path (trapezoidal rule, exact for the
//   piecewise linear law with its kinks on the path's points; the force
//   jumps to a sigma_c at zero stretch, which does no work) minus the
//   recoverable energy (a t delta / 2) is the dissipated energy.
//
// The bond is stored from both ends, as BondNetwork stores it, and counted
// once. The errors (relative to a sigma_c and a c G_c) are at the round-off
// level (measured: at most 5e-13); they are checked, not printed.

#include "tests.h"

#include <cmath>
#include <meshfrac/fracture/cohesive_bonds.h>

int
main(int argc, char **argv)
{
  using namespace dealii;
  using meshfrac::Fracture::BondNetwork;
  using meshfrac::Fracture::CohesiveBonds;
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;
  const MPI_Comm                   comm = MPI_COMM_SELF;

  const double sigma_c = 825e6, G_c = 3e4, area = 2e-6, L = 1e-3, c = 0.6;
  const double delta_c = 2 * G_c / sigma_c;
  Tensor<1, 3> e({1., 2., -2.});
  e /= e.norm();
  const Point<3> X0(0.1, -0.2, 0.3);

  double        delta = 0; // the prescribed opening
  CohesiveBonds bonds(sigma_c, G_c);
  const auto    positions = [&](const unsigned int i) {
    return i == 0 ? X0 : X0 + (L + c * delta) * e;
  };
  bonds.add({BondNetwork::BrokenBond{0, 1, true},
             BondNetwork::BrokenBond{1, 0, false}},
            {{area, c}, {area, c}},
            positions);
  log << "delta_c [um]: " << std::fixed << std::setprecision(6)
      << bonds.critical_opening() * 1e6 << '\n';
  log.check(std::abs(bonds.critical_opening() / delta_c - 1) < 1e-14,
            "delta_c = 2 G_c / sigma_c");

  // The path in units of delta_c: loading, unloading, compression,
  // reloading to the largest opening, softening, spent.
  const std::vector<double> path = {1e-12,
                                    0.1,
                                    0.2,
                                    0.4,
                                    0.3,
                                    0.1,
                                    0.,
                                    -0.1,
                                    0.,
                                    0.2,
                                    0.4,
                                    0.5,
                                    0.6,
                                    0.8,
                                    1.0,
                                    1.01};
  // The law is extrinsic: at delta = 0+ the force is a sigma_c (the jump
  // at zero stretch does no work).
  double delta_max = 0, work = 0, previous_force = area * sigma_c,
         previous_delta = 0;
  double force_error = 0, balance_error = 0, energy_error = 0;
  bool   opposite = true;
  for (const double s : path)
    {
      delta     = s * delta_c;
      delta_max = meshfrac_test::nan_max(delta_max, delta);
      std::vector<Tensor<1, 3>> force(2);
      bonds.add_forces(positions, force);
      opposite = opposite && (force[0] + force[1]).norm() <=
                               1e-12 * (force[0].norm() + 1e-30);
      // The pull on particle 0 along e: minus its internal force.
      const double pull     = -force[0] * e;
      const double expected = delta <= 0 || delta_max >= delta_c ?
                                0. :
                                area * sigma_c * (1 - delta_max / delta_c) *
                                  std::min(delta / delta_max, 1.);
      // NaN-propagating maxima: a NaN fails the checks.
      force_error =
        meshfrac_test::nan_max(force_error,
                               std::abs(pull - expected) / (area * sigma_c));
      work += 0.5 * (pull + previous_force) * c * (delta - previous_delta);
      previous_force                   = pull;
      previous_delta                   = delta;
      const double dissipated          = bonds.dissipated_energy(comm);
      const double expected_dissipated = delta_max >= delta_c ?
                                           area * c * G_c :
                                           0.5 * area * c * sigma_c * delta_max;
      energy_error =
        meshfrac_test::nan_max(energy_error,
                               std::abs(dissipated - expected_dissipated) /
                                 (area * c * G_c));
      balance_error = meshfrac_test::nan_max(
        balance_error,
        std::abs(work - 0.5 * pull * c * std::max(delta, 0.) - dissipated) /
          (area * c * G_c));
    }
  log.check(opposite, "equal and opposite forces on the two ends");
  log.check(force_error < 1e-9, "traction of the linear softening law");
  log.check(energy_error < 1e-9, "dissipated energy a c sigma_c delta_max / 2");
  log.check(balance_error < 1e-9,
            "work of the force = recoverable + dissipated energy");
  log.check(bonds.n_bonds(comm) == 0 && bonds.holding_pairs().empty(),
            "a bond opened to delta_c is spent and no longer holds");
  log << std::fixed << std::setprecision(6)
      << "dissipated energy when spent / (a c G_c): "
      << bonds.dissipated_energy(comm) / (area * c * G_c) << '\n';
  return log.status();
}
