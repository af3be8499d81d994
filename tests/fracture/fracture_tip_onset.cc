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
// - the tips run straight (mode I: every segment within 5 degrees of the
//   crack line) and never faster than the plane-stress Rayleigh speed, at
//   every advance.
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
  using namespace meshfrac::Fracture;

  FractureParameters tip_model;
  tip_model.propagation = FractureParameters::Propagation::crack_tip_opening_angle;
  tip_model.branching   = false;
  CrackTipCriterion criterion;
  criterion.critical_angle = tip_model.critical_opening_angle;
  criterion.distance       = tip_model.opening_distance;
  const double K_c         = criterion.equivalent_toughness(
    meshfrac::Material::MaterialParameters().youngs_modulus);

  std::vector<double> onsets, expected;
  for (const double a : {0.004, 0.006})
    {
      meshfrac_test::PlateSetup setup;
      setup.height  = 0.0405;
      setup.cells_y = 81;
      const double W = setup.width;
      const double sigma_c =
        K_c / (std::sqrt(M_PI * a) * std::sqrt(1 / std::cos(M_PI * a / W)));
      // sigma_c at 30 us, run to 1.25 sigma_c.
      setup.traction  = 1e9;
      setup.ramp_time = 30e-6 * setup.traction / sigma_c;
      setup.end_time  = 1.25 * 30e-6;
      const auto plate =
        meshfrac_test::centre_cracked_plate(setup, a, 0.5 * M_PI, tip_model);
      double onset = 0;
      plate->run([&](const double time) {
        for (const auto &tip : plate->fracture->crack_tips()->cracks().tips())
          if (onset == 0 && tip.grown > 0)
            onset = setup.traction * time / setup.ramp_time;
      });
      const CrackTipPropagation &tips = *plate->fracture->crack_tips();
      double                     tilt = 0;
      for (const auto &segment : tips.cracks().segments())
        {
          const dealii::Tensor<1, 3> d = segment.b - segment.a;
          tilt =
            meshfrac_test::nan_max(tilt, std::asin(std::abs(d[1]) / d.norm()));
        }
      log << std::fixed << std::setprecision(2) << "a = " << a * 1e3
          << " mm: expected onset " << sigma_c / 1e6 << " MPa, measured "
          << onset / 1e6 << " MPa (" << std::setprecision(1)
          << 100 * (onset / sigma_c - 1) << "%), "
          << tips.cracks().segments().size() - 1 << " segments, largest tilt "
          << tilt * 180 / M_PI << " deg, largest speed " << std::setprecision(0)
          << tips.largest_speed() << " m/s of " << tips.maximum_speed()
          << '\n';
      log.check(onset > 0 && std::abs(onset / sigma_c - 1) < 0.15,
                "onset within 15% of K = K_c at a = " +
                  std::to_string(int(a * 1e3)) + " mm");
      log.check(tilt < 5 * M_PI / 180, "mode I crack runs straight");
      log.check(tips.largest_speed() <= tips.maximum_speed() * (1 + 1e-12),
                "never faster than the Rayleigh speed");
      onsets.push_back(onset);
      expected.push_back(sigma_c);
    }
  const double ratio = onsets[0] / onsets[1], closed = expected[0] / expected[1];
  log << std::setprecision(3) << "K_c " << K_c / 1e6
      << " MPa sqrt(m); onset ratio " << ratio << ", closed form " << closed
      << '\n';
  log.check(std::abs(ratio / closed - 1) < 0.10,
            "onset loads follow sqrt(a sec(pi a / W)) within 10%");
  return log.status();
}
