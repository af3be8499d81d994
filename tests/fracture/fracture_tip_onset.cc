// Onset of the crack-tip opening angle criterion against fracture mechanics
// (issue 17; doc/theory.md section 4.9, doc/verification.md section 8): a
// centre-cracked plate (the plate of fracture_test_tools.h, 20 mm wide,
// 40.5 mm high, 1 mm thick, particle spacing 0.5 mm, elastic Al) with a
// through crack of length 2a on its symmetry line, cut by the crack-tip
// model, pulled by a remote traction ramped so that the tips should start
// at 30 us, and started with the velocity field of the uncracked plate under
// that ramp (Plate::start_with_ramp_velocity()), so that the load starts no
// stress wave: quasi-static but for the waves the crack sends out (without
// it the plate's extension mode, 2H / c = 16 us, moved the onsets by up to
// 20%). Propagation = crack tip opening angle with the defaults
// (psi_c = 5.5 deg read over D = 1 mm) and no branching (see
// fracture_tip_branching); nucleation is switched off (Critical stress factor
// 1e3), so only the tips can grow. The symmetric plate has no bending mode.
//
// For an elastic crack the criterion is met at the stress intensity
// K_c = CrackTipCriterion::equivalent_toughness(E), 57.9 MPa sqrt(m) (the
// near-tip opening delta = (8 K / E) sqrt(r / 2 pi) fitted like the criterion
// fits it). A centre crack in a strip has K = sigma sqrt(pi a)
// sqrt(sec(pi a / W)) (Feddersen; 0.3% for 2a / W <= 0.7, Tada, Paris and
// Irwin), so the tips must start at sigma_c = K_c / (sqrt(pi a)
// sqrt(sec(pi a / W))). Checks:
//
// - for a = 4 and 6 mm the remote traction at the first advance is within
//   15% of sigma_c (the near-tip opening deviates from sqrt(r) by about 3%
//   at r <= D = a / 4 (the Griffith profile sqrt(2 a r - r^2)), and the
//   opening is read within two particle spacings of the tip);
// - the ratio of the two onset tractions is within 10% of the closed-form
//   ratio (the toughness cancels): sqrt(6 / 4) sqrt(sec(0.3 pi) /
//   sec(0.2 pi)) = 1.436;
// - mesh objectivity: the same plate at twice the spacing (h = 1 mm, one
//   cell through the thickness) starts within 10% of the 0.5 mm plate's
//   onset at both crack lengths (the bound between h and h/2; the
//   pair 0.5 / 0.25 mm, 16 times the cost, is in
//   benchmarks/crack_tip_objectivity);
// - the tips run straight (mode I: every segment within 5 degrees of the
//   crack line) and never faster than the plane-stress Rayleigh speed, at
//   every advance.
//
// All of it with cell Gauss integration and again with nodal integration
// (EFG/Integration = particles, the fast path of doc/explicit.md) at
// 0.5 mm; the 1 mm comparison only with cell Gauss points: nodal
// integration at 1 mm, one particle spacing per Opening distance, starts
// 24-34% early (measured), so the nodal path needs a spacing of at most
// half the opening distance at a tip (doc/fracture.md).
//
// Same output on 1 and 2 ranks: the tips' decisions come from collective
// reads.

#include "fracture_test_tools.h"
#include "tests.h"

#include <cmath>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;

  using Integration = meshfrac::EFG::EFGParameters::Integration;
  for (const auto &[integration, name] :
       {std::make_pair(Integration::cell_gauss, "cell Gauss"),
        std::make_pair(Integration::particles, "nodal")})
    {
      log << name << " integration:\n";
      std::vector<double> onsets, expected;
      for (const double a : {0.004, 0.006})
        {
          const meshfrac_test::OnsetResult r =
            meshfrac_test::crack_tip_onset(a, 1, integration);
          log << std::fixed << std::setprecision(2) << "a = " << a * 1e3
              << " mm: expected onset " << r.expected / 1e6
              << " MPa, measured " << r.onset / 1e6 << " MPa ("
              << std::setprecision(1) << 100 * (r.onset / r.expected - 1)
              << "%), " << r.segments << " segments, largest tilt "
              << r.tilt * 180 / M_PI << " deg, largest speed "
              << std::setprecision(0) << r.largest_speed << " m/s of "
              << r.maximum_speed << '\n';
          log.check(r.onset > 0 && std::abs(r.onset / r.expected - 1) < 0.15,
                    "onset within 15% of K = K_c at a = " +
                      std::to_string(int(a * 1e3)) + " mm");
          log.check(r.tilt < 5 * M_PI / 180, "mode I crack runs straight");
          log.check(r.largest_speed <= r.maximum_speed * (1 + 1e-12),
                    "never faster than the Rayleigh speed");
          onsets.push_back(r.onset);
          expected.push_back(r.expected);
          if (integration != Integration::cell_gauss)
            continue;
          // The same plate at twice the spacing (1 mm): the mesh
          // objectivity.
          const double coarse = meshfrac_test::crack_tip_onset(a, 0.5).onset;
          log << std::setprecision(2) << "  at h = 1 mm: " << coarse / 1e6
              << " MPa (" << std::setprecision(1)
              << 100 * (coarse / r.onset - 1) << "% from h = 0.5 mm)\n";
          log.check(coarse > 0 && std::abs(coarse / r.onset - 1) < 0.10,
                    "onset changes by less than 10% between h and h/2");
        }
      const double ratio  = onsets[0] / onsets[1],
                   closed = expected[0] / expected[1];
      log << std::setprecision(3) << "K_c "
          << meshfrac_test::crack_tip_toughness() / 1e6
          << " MPa sqrt(m); onset ratio " << ratio << ", closed form "
          << closed << '\n';
      log.check(std::abs(ratio / closed - 1) < 0.10,
                "onset loads follow sqrt(a sec(pi a / W)) within 10%");
    }
  return log.status();
}
