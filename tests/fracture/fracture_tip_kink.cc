// Turning of a crack tip under mixed mode I/II (issue 17; doc/theory.md
// section 4.9, doc/verification.md section 8): the plate of
// fracture_test_tools.h (20 mm wide, 40.5 mm high, 1 mm thick, particle
// spacing 0.5 mm, elastic Al) with a centre through crack of length 2a = 8 mm
// inclined at beta = 45 degrees to the load axis y, cut by the crack-tip
// model, pulled by a remote traction ramped so that the tips start at about
// 30 us, from the ramp's velocity field (as in fracture_tip_onset).
// Nucleation is off, no branching.
//
// An inclined crack under remote tension sigma has K_I = sigma sqrt(pi a)
// sin^2(beta) and K_II = sigma sqrt(pi a) sin(beta) cos(beta), K_II / K_I =
// cot(beta) = 1 (a strip of finite width changes both alike to within a few
// per cent), so the maximum tangential stress criterion (Erdogan and Sih
// 1963) kinks both tips by theta_c = 2 atan((1 - sqrt(1 + 8 r^2)) / (4 r)) =
// -53.13 degrees (clockwise seen from +z: towards the plane normal to the
// load). The tips read K_II / K_I from the sliding and opening of their
// faces. Checks: each tip's first segment turns from the crack by theta_c
// within 5 degrees (a 10% error in the mixity moves theta_c by 1.6
// degrees), and the tips then run towards the plane normal to the load
// (their last segments within 20 degrees of the x axis).
//
// Same output on 1 and 2 ranks.

#include "fracture_test_tools.h"
#include "tests.h"

#include <cmath>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;
  using namespace meshfrac::Fracture;
  const double degree = M_PI / 180;

  FractureParameters tip_model;
  tip_model.propagation = FractureParameters::Propagation::crack_tip_opening_angle;
  tip_model.branching   = false;

  meshfrac_test::PlateSetup setup;
  setup.height   = 0.0405;
  setup.cells_y  = 81;
  const double a = 0.004, beta = 45 * degree;
  const double expected = maximum_tangential_stress_angle(1 / std::tan(beta));
  // The onset of the equivalent mode I stress intensity
  // cos(theta/2) [K_I cos^2(theta/2) - 3/2 K_II sin(theta)] at 30 us.
  CrackTipCriterion criterion;
  criterion.critical_angle = tip_model.critical_opening_angle;
  criterion.distance       = tip_model.opening_distance;
  const double K_c         = criterion.equivalent_toughness(
    meshfrac::Material::MaterialParameters().youngs_modulus);
  const double c = std::cos(expected / 2), s_b = std::sin(beta),
               c_b = std::cos(beta);
  const double K_per_stress =
    std::sqrt(M_PI * a) * c *
    (s_b * s_b * c * c - 1.5 * s_b * c_b * std::sin(expected));
  setup.traction  = 1e9;
  setup.ramp_time = 30e-6 * setup.traction * K_per_stress / K_c;
  setup.end_time  = 40e-6;

  const auto plate =
    meshfrac_test::centre_cracked_plate(setup, a, beta, tip_model);
  plate->run();

  const ThroughCracks &cracks = plate->fracture->crack_tips()->cracks();
  log << std::fixed << std::setprecision(2) << "expected kink "
      << expected / degree << " deg\n";
  for (unsigned int t = 0; t < cracks.tips().size(); ++t)
    {
      const auto &tip = cracks.tips()[t];
      // The tip's path: the initial crack, then its segments.
      const unsigned int n = tip.path.size();
      if (n < 4)
        {
          log << "tip " << t << ": did not grow twice\n";
          log.check(false, "tip " + std::to_string(t) + " kinks");
          continue;
        }
      const dealii::Tensor<1, 3> before = tip.path[1] - tip.path[0],
                                 first  = tip.path[2] - tip.path[1],
                                 last   = tip.path[n - 1] - tip.path[n - 2];
      const double kink =
        std::atan2(cross_product_3d(before, first)[2], before * first);
      const double to_x =
        std::acos(std::abs(last[0]) / last.norm());
      log << "tip " << t << ": " << n - 2 << " segments, first kink "
          << kink / degree << " deg, last segment " << to_x / degree
          << " deg from the x axis\n";
      log.check(std::abs(kink - expected) < 5 * degree,
                "tip " + std::to_string(t) +
                  " kinks by the maximum tangential stress angle");
      log.check(to_x < 20 * degree,
                "tip " + std::to_string(t) +
                  " runs normal to the load");
    }
  return log.status();
}
