// Mode-I edge-cracked plate in tension (issue 7): a 20 x 20.5 x 1 mm plate
// with a 5 mm through edge crack on its symmetry line y = H / 2, pulled at
// y = 0 and y = H by a remote traction ramped to 500 MPa over 20 us, run to
// 12 us, elastic, fracture at 3 x 275 MPa (fracture_test_tools.h). Checks:
//
// - the crack grows (its failed points reach at least 4 particle spacings
//   ahead of the initial tip) straight ahead: every failed point lies within
//   one particle spacing (0.5 mm) of the symmetry line, and the facet
//   normals are within 30 degrees of the load axis y;
// - determinism: a second identical run breaks exactly the same number of
//   bonds;
// - the same problem rotated by 30 degrees about the oblique axis (1, 2, 3):
//   the bond network is the same (exactly: bonds are rotation invariant);
//   the crack grows as far (within one spacing) along the rotated line
//   (within one spacing), with facets normal to the load, and breaks as
//   many bonds within 10%: the crack front advances by whole facets of
//   about 8 bonds each (5% of the count), and round-off of the rotation
//   may decide which of two equally loaded points fails first.
//
// The traction on the grown crack's faces is neither asserted nor printed:
// at 12 us the crack has just run and its faces ring with the waves of the
// growth (doc/fracture.md), so no bound on it would follow from the physics
// at this instant; fracture_traction_free asserts the faces of a stationary
// crack.
//
// Same output on 1 and 2 ranks: the facets are gathered and sorted by
// position, bond breaking is geometric.

#include "fracture_test_tools.h"
#include "tests.h"

#include <cmath>
#include <tuple>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;
  log << std::fixed;

  const meshfrac_test::PlateSetup setup;
  const double                    h = setup.spacing();

  // The path of a run: growth, largest distance from the line (both in
  // spacings) and largest facet tilt; printed to the log if @p name is not
  // empty.
  const auto path_summary = [&](const meshfrac_test::PlateResult &result,
                                const std::string                &name) {
    double deviation = 0, tip = setup.crack_length, tilt = 0;
    for (unsigned int f = 0; f < result.centres.size(); ++f)
      {
        // NaN-propagating maxima: a NaN fails the checks.
        using meshfrac_test::nan_max;
        deviation =
          nan_max(deviation,
                  std::abs(result.centres[f][1] - 0.5 * setup.height));
        tip  = nan_max(tip, result.centres[f][0]);
        tilt = nan_max(tilt,
                       std::acos(std::min(1., std::abs(result.normals[f][1]))));
      }
    if (!name.empty())
      log << name << ": " << result.bonds << " bonds, " << result.broken_bonds
          << " broken, " << result.centres.size() << " failed points"
          << std::setprecision(2)
          << "\n  crack growth / spacing: " << (tip - setup.crack_length) / h
          << "\n  largest distance of a failed point from the symmetry line "
             "/ spacing: "
          << deviation / h
          << "\n  largest facet tilt from the load axis [deg]: "
          << tilt * 180 / M_PI << '\n';
    return std::make_tuple((tip - setup.crack_length) / h, deviation / h, tilt);
  };

  const dealii::Tensor<1, 3> z({0., 0., 1.}), oblique({1., 2., 3.});
  const auto reference = meshfrac_test::run_edge_cracked_plate(setup, z, 0);
  const auto [growth, deviation, tilt] = path_summary(reference, "plate");
  log.check(growth >= 4, "crack grows by at least 4 spacings");
  log.check(deviation <= 1, "path within one spacing of the line");
  log.check(tilt < M_PI / 6, "facets normal to the load");

  const auto again = meshfrac_test::run_edge_cracked_plate(setup, z, 0);
  log.check(again.broken_bonds == reference.broken_bonds &&
              again.centres.size() == reference.centres.size(),
            "an identical run breaks the same bonds");

  // The rotated run: its counts are printed to stdout only (round-off of
  // the rotation may decide which of two equally loaded points fails first,
  // also between 1 and 2 ranks).
  const auto rotated =
    meshfrac_test::run_edge_cracked_plate(setup, oblique, M_PI / 6);
  log.check(rotated.bonds == reference.bonds,
            "rotation keeps the bond network");
  const auto [rotated_growth, rotated_deviation, rotated_tilt] =
    path_summary(rotated, "");
  const double bond_difference =
    std::abs(double(rotated.broken_bonds) - double(reference.broken_bonds)) /
    reference.broken_bonds;
  std::cout << "rotated plate: " << rotated.broken_bonds << " broken bonds ("
            << reference.broken_bonds << " unrotated), "
            << rotated.centres.size() << " failed points, growth "
            << rotated_growth << ", deviation " << rotated_deviation
            << " spacings, tilt " << rotated_tilt * 180 / M_PI << " deg\n";
  log.check(std::abs(rotated_growth - growth) <= 1,
            "the rotated crack grows as far (within one spacing)");
  log.check(rotated_deviation <= 1,
            "the rotated path is the rotated line (within one spacing)");
  log.check(rotated_tilt < M_PI / 6, "rotated facets normal to the load");
  log.check(bond_difference <= 0.1,
            "the rotated run breaks as many bonds (within 10%)");
  return log.status();
}
