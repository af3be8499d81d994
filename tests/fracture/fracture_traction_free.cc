// Traction-free crack faces (issue 7): the plate of fracture_test_tools.h,
// elastic, pulled by a remote traction ramped to 200 MPa over 10 us and
// then held to 16 us, with a stationary edge crack of length a = 10 h
// (h = 0.5 mm, the particle spacing) on the symmetry line y = H / 2, made
// in two ways:
//
// - cut: no pre-existing crack; at t = 2 us (20% of the load, before the
//   waves from the loaded edges meet on the symmetry line) the crack is cut
//   in through the fracture model (FractureModel::cut(): facets, the strips
//   between them, the points on the facets deactivated, the affected shape
//   functions and deformation gradients rebuilt, as for a grown crack): a
//   row of facets of radius r_f = h (1.5 h with nodal integration, see
//   main()), centres h / 2 apart from x = 0 to x = a - r_f;
// - reference: the pre-existing crack of the tests, a visibility obstacle
//   (the exact cut, no facets).
//
// The critical stress is 100 x yield: no crack grows. Measured at the
// active points of the row next to the crack's plane on each side (the
// Gauss point rows 0.29 h from it; with nodal integration the particle
// rows 0.5 h from it) with 0 < x < a - 2 h (away from the tip's
// singular field): the magnitude |sigma_yy| of every sample, averaged over
// the held load (8 to 16 us, 33 samples) and over the points, over the
// remote traction. The magnitude is taken per sample, so that stresses of
// opposite sign (the faces ring with the waves that the loading and the cut
// send through the plate) cannot cancel: the ringing counts against the
// bound (the boundary condition holds at every instant). Observed: 0.062
// (cut), 0.045 (exact cut), 0.983 (no crack); the mean over time before the
// magnitude gave 0.061, 0.045, 0.983: the ringing is small next to the
// discretisation error. In the exact solution sigma_yy vanishes on the faces
// and grows away from them only slowly (like sigma (d / a)^3 at a distance
// d from the faces of a crack in a large plate: 2e-5 sigma here). Checks:
//
// - without a crack these points carry the remote traction (within 10%:
//   the held load; the measure sees the load);
// - the faces of the cut crack are traction free: below 10% of the remote
//   traction;
// - as free as those of the exact cut (the visibility obstacle) at this
//   resolution, within 5% of the remote traction: what remains is the
//   discretisation's (the one-sided linear MLS fit over one support radius
//   next to a face), not the facets'.
//
// All of it twice: with cell Gauss points and with nodal integration
// (EFG/Integration = particles; the same closed-form facts, the same
// bounds).
//
// Same output on 1 and 2 ranks: the cut facets are the same list on every
// rank, the rest is deterministic.

#include "fracture_test_tools.h"
#include "tests.h"

#include <cmath>
#include <map>

namespace
{
  using namespace dealii;

  /**
   * Run @p plate and return the mean over the points within @p band of the
   * crack's plane (see above) and over the samples from @p first_sample on of
   * |sigma_yy| (the magnitude of every sample, so that stresses of
   * opposite signs cannot cancel), over @p traction; call @p at_step(time)
   * after every step (before its sample). Collective.
   */
  double
  face_normal_stress(meshfrac_test::Plate              &plate,
                     const double                       first_sample,
                     const double                       traction,
                     const double                       band,
                     const std::function<void(double)> &at_step = {})
  {
    const auto                    &setup = plate.setup;
    const double                   h     = setup.spacing();
    std::map<unsigned int, double> sums;
    unsigned int                   n_samples   = 0;
    double                         next_sample = first_sample;
    plate.run([&](const double time) {
      if (at_step)
        at_step(time);
      if (time < next_sample)
        return;
      for (unsigned int q = 0; q < plate.system->n_local_points(); ++q)
        {
          const Point<3> x =
            plate.rotate_back(plate.system->reference_point(q));
          if (plate.system->is_active(q) &&
              std::abs(x[1] - 0.5 * setup.height) < band && x[0] > 0 &&
              x[0] < setup.crack_length - 2 * h)
            sums[q] += std::abs(plate.system->cauchy_stress(q)[1][1]);
        }
      ++n_samples;
      next_sample += 0.25e-6;
    });
    double mean = 0;
    for (const auto &[q, sum] : sums)
      mean += sum / n_samples;
    const double n_points =
      Utilities::MPI::sum(static_cast<double>(sums.size()), MPI_COMM_WORLD);
    return Utilities::MPI::sum(mean, MPI_COMM_WORLD) / n_points / traction;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;
  log << std::fixed << std::setprecision(3);

  using Integration = meshfrac::EFG::EFGParameters::Integration;
  for (const auto &[integration, name] :
       {std::make_pair(Integration::cell_gauss, "cell Gauss points"),
        std::make_pair(Integration::particles, "nodal integration")})
    {
      meshfrac_test::PlateSetup setup;
      setup.traction    = 200e6;
      setup.ramp_time   = 10e-6;
      setup.end_time    = 16e-6;
      setup.integration = integration;
      const double h = setup.spacing(), t_cut = 2e-6, hold = 8e-6;
      // The row of points on each side of the crack's plane: the Gauss
      // points 0.29 h from it, the particles 0.5 h.
      const bool   nodal = integration == Integration::particles;
      const double band  = nodal ? h : 0.5 * h;
      // The facet radius: h, or 1.5 h with nodal integration. The cut must
      // block the lines of sight between the particle rows on the plate's
      // faces z = 0 and z = T = 2 h, which run in the faces themselves;
      // there an octagon of radius h about mid-thickness reaches only with
      // its corners (its in-radius is 0.92 h < T / 2), so such a cut leaves
      // the faces' rows joined (measured: 1.33 of the remote traction at
      // the points next to the plane). The Gauss points lie 0.1 h inside
      // the faces, where radius h cuts their lines of sight.
      const double               r_f = nodal ? 1.5 * h : h;
      const dealii::Tensor<1, 3> z({0., 0., 1.});
      const double               no_growth = 100;

      std::vector<meshfrac::Fracture::CrackFacet> crack;
      for (double x = 0; x <= setup.crack_length - r_f + 1e-9 * h; x += 0.5 * h)
        {
          meshfrac::Fracture::CrackFacet facet;
          facet.centre =
            dealii::Point<3>(x, 0.5 * setup.height, 0.5 * setup.thickness);
          facet.normal = dealii::Tensor<1, 3>({0., 1., 0.});
          facet.radius = r_f;
          facet.time   = t_cut;
          crack.push_back(facet);
        }
      meshfrac_test::Plate cut_plate(setup, z, 0, false, no_growth);
      unsigned int         n_cut = 0;
      const double         cut   = face_normal_stress(
        cut_plate, hold, setup.traction, band, [&](const double time) {
          if (n_cut == 0 && time >= t_cut)
            n_cut = cut_plate.fracture->cut(crack);
        });

      meshfrac_test::Plate reference_plate(setup, z, 0, true, no_growth);
      const double         reference =
        face_normal_stress(reference_plate, hold, setup.traction, band);

      meshfrac_test::Plate uncut_plate(setup, z, 0, false, no_growth);
      const double         uncut =
        face_normal_stress(uncut_plate, hold, setup.traction, band);

      log << name << ": facets cut in: " << n_cut << " of " << crack.size()
          << '\n'
          << "mean over the held load of |sigma_nn| at the points next to the "
             "crack's plane / remote traction: cut crack "
          << cut << ", exact cut (visibility obstacle) " << reference
          << ", no crack " << uncut << '\n';
      log.check(std::abs(uncut - 1) < 0.1,
                "without a crack the points carry the remote traction");
      log.check(cut < 0.1, "the faces of the cut crack are traction free");
      log.check(std::abs(cut - reference) < 0.05,
                "as free as those of the exact cut");
    }
  return log.status();
}
