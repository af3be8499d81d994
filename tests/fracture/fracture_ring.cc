// Expanding ring fragmentation (issue 7): prm/ring_fragmentation.prm, the
// coarsest mesh of the refinement study in doc/fracture.md (a 4 mm long
// section of the experiment's tube, 2 mm cells, 2 through the wall), elastic,
// a uniform radial velocity v0 = 150 m/s at t = 0, free ends, fracture at
// sigma_c = 3 x 275 MPa, cracks starting at flaws (one per 4 mm cube, with a
// 5% scatter of their critical value), run to the study's end time. Checks:
//
// - hoop stress history before fracture: a free thin ring given v0 breathes,
//   v = v0 cos(w t), w = c / R, c = sqrt(E / rho), so its hoop stress is
//   sigma(t) = rho c v0 sin(w t) (E v0 t / R at early times) and its elastic
//   energy V sigma^2 / (2 E). The internal energy at the last statistics row
//   before the first failure is within 3% of it: the ring starts in
//   uniaxial hoop strain (sigma_theta = (lambda + 2 mu) eps) and the release
//   waves from its free faces leave radial and axial ringing (measured: 1.2%
//   below; the 1/r variation of the strain through the wall adds 0.02%).
// - first failure time: sigma(t) reaches the critical value, which the
//   scatter puts within (1 -+ s) sigma_c, at a flaw whose hoop strain is
//   that of the mean radius R times R / r, r between the inner and outer
//   radius. So the first failure lies between the times at which
//   sigma(t) r_i / R = (1 - s) sigma_c and sigma(t) r_o / R = (1 + s)
//   sigma_c (1.533 and 1.787 us), widened by 1% for the ringing (measured:
//   1.633, 1.597 and 1.551 us from the 2 mm to the 0.5 mm mesh).
// - fragments: the ring breaks into several pieces, and their count at the
//   end time lies within 8 .. 2 N_G. The lower bound is physical: a
//   fragment longer than 2 R sigma_c / (rho c v0) = 16 mm re-loads to
//   sigma_c before the release waves from its ends meet, so it breaks again
//   (at most 8 fragments of the 127 mm circumference are that long). The
//   upper bound is Grady's (1988) energy-balance estimate of the fragment
//   size of a brittle expanding ring, s = (sqrt(24) K / (rho c epsdot))^(2/3)
//   (a 1D ring at the uniform hoop strain rate epsdot, fragments formed at
//   once, the kinetic energy of a fragment relative to its centre of mass
//   spent on the fracture energy G = K^2 / E of its crack), with
//   N_G = 2 pi R / s fragments. The stress criterion has no fracture energy
//   of its own; a row of points of spacing w that fails abruptly at sigma_c
//   releases sigma_c^2 / (2 E) per unit volume over the band, G =
//   sigma_c^2 w / (2 E) (the crack band of Bazant and Oh, 1983), so
//   K = sigma_c sqrt(w / 2). Inputs: sigma_c = 825 MPa, w = 2 mm (Cell
//   size), rho c = 1.37e7 kg/(m^2 s), epsdot = v0 / R = 7424 1/s (the
//   initial rate, the largest: it gives the most fragments): s = 11.6 mm,
//   N_G = 10.9. Grady's estimate is a mean, not a bound, so the bound
//   allows a factor 2 on it (for its accuracy of a factor of order 2 and
//   for a crack band narrower than w: w / 2 gives 1.26 N_G): at most 21
//   fragments. It would catch a ring that fragments without the shielding
//   of the release waves, where every flaw along the circumference breaks
//   (about 32 of them, one per 4 mm). Measured: 11 (the refinement study of
//   doc/fracture.md: 11, 12 and 9 from the coarsest to the finest mesh).
//   The count has settled: it is the same over the last 2 us of the run
//   (measured: unchanged from 3.05 us to 6 us).
// - energy balance after fracture: the largest energy error (kinetic +
//   internal - external, over the peak energy) over the whole run stays
//   below 1e-3 (the scheme's identity), and the independent account
//   (doc/theory.md section 1.6: the elastic energy of the active points'
//   stresses, the stored energy of the deactivated points at their
//   deactivation, kinetic energy, against the external work) closes to
//   0.25% of the peak energy (measured 0.047%). Had the release of a
//   deactivated point been lost, the account would be off by the stored
//   energy of the deactivated points (measured: 2.4% of the peak energy at
//   the end, ten times the bound; with the cohesive bonds their energy is
//   10%); the work balance cannot see it.
//
// - nodal integration: the same ring with EFG/Integration = particles (the
//   failed points are the particles, 3 through the wall; the stabilisation
//   follows the cuts): the checks above with the same bounds, which do not
//   depend on the integration (the ring solution, the scattered critical
//   stress; for Grady's estimate a crack band of a row of particles of
//   spacing w = 2 mm, the Cell size, as the row of Gauss points; the
//   account includes the stabilisation energy, and that released by
//   failed points and by cuts).
//
// - fracture energy: the same ring with Fracture energy G_c = 30 kJ/m^2
//   (cohesive bonds, Fracture::CohesiveBonds). Once its cracks have opened
//   beyond delta_c (this coarse mesh: all of them; 11 fragments) the
//   dissipated energy is G_c times the area separated: n fragments of a
//   closed ring, n cross-sections of 4 x 0.89 mm. The bond shares (area
//   V / S(n), cosine to the normal) make this exact for a uniform lattice
//   in the bulk; the free faces of the wall, 2 cells thick, perturb them
//   (measured: 1.0104). Checked within 2%, with the energy balance and the
//   independent account (here with the cohesive bonds' recoverable energy
//   a c t delta / 2 and dissipation a c sigma_c delta_max / 2 from the
//   law, Fracture::CohesiveBonds).
//
// The printed values are the same on 1 and 2 ranks (the facets are gathered
// and sorted by position, bond breaking and the fragment count are
// geometric): fracture_ring.output and fracture_ring.mpirun=2.output are
// identical.

#include "explicit_test_tools.h"
#include "tests.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;
  log << std::fixed;

  // The study's parameter file, writing to "result".
  std::ifstream      file(MESHFRAC_SOURCE_DIR "/prm/ring_fragmentation.prm");
  std::ostringstream input;
  input << file.rdbuf() << "set Output directory = result\n";
  meshfrac_test::run_meshfrac(input.str());

  const double E = 69e9, rho = 2719, v0 = 150, scatter = 0.05;
  const double sigma_c      = 3 * 275e6;
  const double outer_radius = 0.5 * 0.0413, h = 0.00089, length = 0.004;
  const double inner_radius = outer_radius - h;
  const double R            = outer_radius - 0.5 * h;
  const double c            = std::sqrt(E / rho);
  const double volume       = 2 * M_PI * R * h * length;
  // Hoop stress of the breathing ring at time t, and the time at which it
  // reaches @p stress.
  const auto hoop_stress = [&](const double t) {
    return rho * c * v0 * std::sin(c * t / R);
  };
  const auto time_of = [&](const double stress) {
    return R / c * std::asin(stress / (rho * c * v0));
  };

  // The checks of a run without fracture energy, written to @p directory.
  const auto check_run = [&](const std::string &directory) {
    const auto statistics = meshfrac_test::read_csv(directory + "/statistics.csv");
    const std::vector<double> &time = statistics[0], &internal = statistics[4],
                              &fragments    = statistics[8],
                              &energy_error = statistics[9],
                              &facets       = statistics[13];

    std::ifstream     summary_file(directory + "/summary.json");
    std::stringstream summary;
    summary << summary_file.rdbuf();
    const std::string key   = "\"first_failure_time\": ";
    const auto        where = summary.str().find(key);
    const double      first_failure =
      where == std::string::npos ?
             0. :
             std::stod(summary.str().substr(where + key.size()));

    unsigned int before = 0;
    while (before + 1 < time.size() && facets[before + 1] == 0)
      ++before;
    const double expected_energy =
      volume * std::pow(hoop_stress(time[before]), 2) / (2 * E);
    log << std::setprecision(3) << "internal energy at t = " << time[before] * 1e6
        << " us (before the first failure) / V sigma(t)^2 / (2 E): "
        << internal[before] / expected_energy << '\n';
    log.check(std::abs(internal[before] / expected_energy - 1) <= 0.03,
              "hoop stress history of the breathing ring (3%)");

    const double earliest =
      0.99 * time_of((1 - scatter) * sigma_c * inner_radius / R);
    const double latest =
      1.01 * time_of((1 + scatter) * sigma_c * outer_radius / R);
    log << "first failure [us]: " << first_failure * 1e6 << " (window "
        << earliest * 1e6 << " .. " << latest * 1e6
        << "; sigma_c R / (E v0) = " << sigma_c * R / (E * v0) * 1e6
        << ", ring solution at R " << time_of(sigma_c) * 1e6 << ")\n";
    log.check(first_failure >= earliest && first_failure <= latest,
              "first failure when the ring's hoop stress reaches the scattered "
              "critical stress");

    const unsigned int count         = fragments.back();
    unsigned int       settled_since = time.size() - 1;
    while (settled_since > 0 && fragments[settled_since - 1] == count)
      --settled_since;
    // Grady's (1988) estimate with the crack-band fracture energy (above).
    const double band_width = 2e-3;
    const double K          = sigma_c * std::sqrt(band_width / 2);
    const double grady_size =
      std::pow(std::sqrt(24.) * K / (rho * c * v0 / R), 2. / 3.);
    const double grady_count = 2 * M_PI * R / grady_size;
    log << "fragments at " << time.back() * 1e6 << " us: " << count
        << ", the same since " << time[settled_since] * 1e6
        << " us; Grady's fragment size [mm] " << grady_size * 1e3
        << ", count N_G " << grady_count << '\n';
    log.check(count >= 8 && count <= 2 * grady_count,
              "fragment count within 8 (re-loading bound) .. 2 N_G (Grady's "
              "estimate)");
    log.check(time.back() - time[settled_since] >= 2e-6,
              "fragment count settled over the last 2 us");

    const double largest_error =
      std::accumulate(energy_error.begin(), energy_error.end(), 0., meshfrac_test::nan_max);
    const double account = meshfrac_test::largest_account_error(statistics);
    log << std::scientific << std::setprecision(1)
        << "largest energy error / peak energy: " << largest_error << '\n'
        << std::fixed << std::setprecision(4)
        << "largest independent account error / peak energy: " << 100 * account
        << "%\n";
    log.check(largest_error < 1e-3, "energy balance holds after fracture");
    log.check(account < 2.5e-3,
              "independent energy account holds after fracture (0.25%)");
  };
  check_run("result");

  // The same ring with nodal integration.
  meshfrac_test::run_meshfrac(input.str() + "set Output directory = nodal\n"
                                            "subsection EFG\n"
                                            "  set Integration = particles\n"
                                            "end\n");
  log << "nodal integration (EFG/Integration = particles):\n";
  check_run("nodal");

  // The same ring with a fracture energy.
  const double G_c = 3e4;
  meshfrac_test::run_meshfrac(input.str() + "set Output directory = cohesive\n"
                                            "subsection Fracture\n"
                                            "  set Fracture energy = 3e4\n"
                                            "end\n");
  const auto cohesive = meshfrac_test::read_csv("cohesive/statistics.csv");
  const std::vector<double> &cohesive_fragments = cohesive[8],
                            &cohesive_error     = cohesive[9],
                            &dissipated         = cohesive[18];
  const double separated = cohesive_fragments.back() * G_c * h * length;
  log << std::fixed << std::setprecision(0)
      << "with G_c = 30 kJ/m^2: fragments " << cohesive_fragments.back()
      << std::setprecision(4) << ", dissipated energy / (fragments G_c A): "
      << dissipated.back() / separated << '\n';
  log.check(std::abs(dissipated.back() / separated - 1) < 0.02,
            "the separated cracks dissipate G_c per unit area (2%)");
  const double largest_cohesive_error =
    std::accumulate(cohesive_error.begin(), cohesive_error.end(), 0., meshfrac_test::nan_max);
  log << std::scientific << std::setprecision(1)
      << "largest energy error / peak energy: " << largest_cohesive_error
      << '\n';
  const double cohesive_account = meshfrac_test::largest_account_error(cohesive);
  log << std::fixed << std::setprecision(4)
      << "largest independent account error / peak energy: "
      << 100 * cohesive_account << "%\n";
  log.check(largest_cohesive_error < 1e-3,
            "energy balance holds with the cohesive work");
  log.check(cohesive_account < 2.5e-3,
            "independent energy account holds with the cohesive bonds (0.25%)");
  return log.status();
}
