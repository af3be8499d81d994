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
// (their last segments within 20 degrees of the x axis). Mesh objectivity:
// the same plate at twice the spacing (h = 1 mm, one cell through the
// thickness) kinks within 5 degrees of the 0.5 mm plate (the bound
// between h and h/2; the pair 0.5 / 0.25 mm is in
// benchmarks/crack_tip_objectivity).
//
// All of it with cell Gauss integration and again with nodal integration
// (EFG/Integration = particles, the fast path of doc/explicit.md) at
// 0.5 mm; the 1 mm comparison with cell Gauss points (nodal integration
// needs a spacing of at most half the opening distance,
// fracture_tip_onset).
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
  const double                             degree = M_PI / 180;
  using Integration = meshfrac::EFG::EFGParameters::Integration;

  const double expected = meshfrac_test::crack_tip_kink_expected();
  log << std::fixed << std::setprecision(2) << "expected kink "
      << expected / degree << " deg\n";
  for (const auto &[integration, name] :
       {std::make_pair(Integration::cell_gauss, "cell Gauss"),
        std::make_pair(Integration::particles, "nodal")})
    {
      log << name << " integration:\n";
      const std::vector<meshfrac_test::KinkResult> tips =
        meshfrac_test::crack_tip_kink(1, integration);
      for (unsigned int t = 0; t < tips.size(); ++t)
        {
          const meshfrac_test::KinkResult &tip = tips[t];
          const std::string                label = "tip " + std::to_string(t);
          if (tip.segments < 2)
            {
              log << label << ": did not grow twice\n";
              log.check(false, label + " kinks");
              continue;
            }
          log << label << ": " << tip.segments << " segments, first kink "
              << tip.kink / degree << " deg, last segment "
              << tip.last_to_x / degree << " deg from the x axis\n";
          log.check(std::abs(tip.kink - expected) < 5 * degree,
                    label + " kinks by the maximum tangential stress angle");
          log.check(tip.last_to_x < 20 * degree,
                    label + " runs normal to the load");
        }
      if (integration != Integration::cell_gauss)
        continue;
      // The same plate at twice the spacing (1 mm): the mesh objectivity.
      const std::vector<meshfrac_test::KinkResult> coarse =
        meshfrac_test::crack_tip_kink(0.5);
      for (unsigned int t = 0; t < tips.size(); ++t)
        {
          const std::string label = "tip " + std::to_string(t);
          const bool        both  = t < coarse.size() &&
                            coarse[t].segments >= 2 && tips[t].segments >= 2;
          if (both)
            log << label << ": first kink at h = 1 mm "
                << coarse[t].kink / degree << " deg\n";
          log.check(both &&
                      std::abs(tips[t].kink - coarse[t].kink) < 5 * degree,
                    label + " kinks alike at h and h/2 (within 5 deg)");
        }
    }
  return log.status();
}
