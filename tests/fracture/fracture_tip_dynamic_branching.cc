// Branching of the crack-tip model in a dynamic run (issue 17; doc/theory.md
// section 4.9, doc/fracture.md "Branching"): the centre-cracked plate of
// fracture_tip_onset (20 x 40.5 x 1 mm, spacing 0.5 mm, elastic Al, a crack
// of 2a = 8 mm normal to the load, nucleation off) with Branching = true, at
// two loading rates. The rule: a tip whose opening slope reaches sqrt(2)
// times the critical one (G = 2 G_c, the energy for two cracks, Eshelby)
// splits into two that leave at -+ the Branching half-angle (15 deg) from the
// direction the tip would have taken. A tip can advance only one segment per
// segment length over the maximum crack speed (the plane-stress Rayleigh
// speed c_R), so under a load that rises faster than a crack at c_R can
// relieve it, the energy at the held tip grows past 2 G_c: it must branch
// (the observed branching of fast cracks, Ravi-Chandar and Knauss 1984;
// doc/theory.md 4.9). Checks:
//
// - slow: the remote traction ramped so that K = K_c at 30 us (the onset
//   run): the tips start, run straight across the plate and leave it, never
//   reaching the branching ratio (the running crack relieves the tip: the
//   largest ratio after the first advance stays below sqrt 2): no branch;
// - fast: K_c reached by the static closed form at 1 us (30 times the rate):
//   the first advance comes later (the load needs the waves' transit), the
//   tips are then held by the speed limit while the ratio rises, and each of
//   the two tips splits once by 3.0 us, at a ratio of at least sqrt 2: four
//   tips, each turned by the half-angle (15 deg within 0.1 deg: the mode I
//   crack of the symmetric plate has no kink of its own), the pattern
//   symmetric about the plate's centre lines (mirror images within 1% of a
//   particle spacing);
// - both: no tip faster than c_R.
//
// Same output on 1 and 2 ranks: the tips' decisions come from collective
// reads.

#include "fracture_test_tools.h"
#include "tests.h"

#include <cmath>

namespace
{
  /// What a run of the branching plate leaves.
  struct BranchingRun
  {
    /// Static K / K_c (the closed form at the traction) at the first
    /// advance and at the first branch (0 if none).
    double first_advance = 0, first_branch = 0;
    /// The ratio of the criterion when the first branch happened, and
    /// the largest ratio after the first advance.
    double ratio_at_branch = 0, largest_ratio_after_advance = 0;
    double largest_speed = 0, maximum_speed = 0;
    std::vector<meshfrac::Fracture::ThroughCracks::Tip> tips;
  };

  /// The plate with its traction ramped so that the static K reaches K_c
  /// at @p onset_time, run to @p end_time. Collective.
  BranchingRun
  run(const double onset_time, const double end_time)
  {
    const double              a     = 0.004;
    meshfrac_test::PlateSetup setup = meshfrac_test::crack_tip_plate(1);
    const double              onset_traction =
      meshfrac_test::centre_crack_onset_traction(a, setup.width);
    setup.traction  = 1e9;
    setup.ramp_time = onset_time * setup.traction / onset_traction;
    setup.end_time  = end_time;
    auto model      = meshfrac_test::crack_tip_model();
    model.branching = true;
    const auto plate =
      meshfrac_test::centre_cracked_plate(setup, a, 0.5 * M_PI, model);
    BranchingRun                                   result;
    const meshfrac::Fracture::CrackTipPropagation &tips =
      *plate->fracture->crack_tips();
    plate->run([&](const double time) {
      const double K = time / onset_time;
      bool         advanced = false;
      for (const auto &tip : tips.cracks().tips())
        advanced = advanced || tip.grown > 0;
      if (advanced && result.first_advance == 0)
        result.first_advance = K;
      else if (advanced)
        result.largest_ratio_after_advance =
          std::max(result.largest_ratio_after_advance, tips.largest_ratio());
      if (tips.cracks().tips().size() > 2 && result.first_branch == 0)
        {
          result.first_branch    = K;
          result.ratio_at_branch = tips.largest_ratio();
        }
    });
    result.tips          = tips.cracks().tips();
    result.largest_speed = tips.largest_speed();
    result.maximum_speed = tips.maximum_speed();
    return result;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;
  const double                             root_two = std::sqrt(2.);
  const meshfrac_test::PlateSetup plate = meshfrac_test::crack_tip_plate(1);

  const BranchingRun slow = run(30e-6, 1.25 * 30e-6);
  log << std::fixed << std::setprecision(3)
      << "slow: first advance at K / K_c " << slow.first_advance
      << ", largest ratio after it " << slow.largest_ratio_after_advance
      << ", tips " << slow.tips.size() << '\n';
  bool left = true;
  for (const auto &tip : slow.tips)
    left = left && !tip.active && tip.largest_turn < 1e-6;
  log.check(slow.first_advance > 0 && slow.tips.size() == 2 && left,
            "slow: the crack runs straight across and out, unbranched");
  log.check(slow.largest_ratio_after_advance < root_two,
            "slow: the running tips stay below the branching ratio");

  const BranchingRun fast = run(1e-6, 3.0e-6);
  log << "fast: first advance at K / K_c " << fast.first_advance
      << ", first branch at " << fast.first_branch << " (ratio "
      << fast.ratio_at_branch << "), tips " << fast.tips.size() << '\n';
  log.check(fast.first_branch > fast.first_advance &&
              fast.ratio_at_branch >= root_two && fast.tips.size() == 4,
            "fast: each tip splits once, at the branching ratio");
  double turn_error = 0, mirror_error = 0;
  for (const auto &tip : fast.tips)
    {
      log << "  tip at (" << std::setprecision(2) << tip.position[0] * 1e3
          << ", " << tip.position[1] * 1e3 << ") mm, turned "
          << tip.largest_turn * 180 / M_PI << " deg\n";
      turn_error = std::max(turn_error,
                            std::abs(tip.largest_turn * 180 / M_PI - 15));
      // The mirror images about x = W / 2 and y = H / 2.
      for (const bool about_x : {true, false})
        {
          dealii::Point<3> image = tip.position;
          if (about_x)
            image[0] = plate.width - image[0];
          else
            image[1] = plate.height - image[1];
          double nearest = 1;
          for (const auto &other : fast.tips)
            nearest = std::min(nearest, image.distance(other.position));
          mirror_error = std::max(mirror_error, nearest);
        }
    }
  log.check(turn_error < 0.1, "fast: the branches leave at -+15 deg");
  log.check(mirror_error < 0.01 * plate.spacing(),
            "fast: the branches are symmetric about the centre lines");

  for (const BranchingRun *r : {&slow, &fast})
    log.check(r->largest_speed <= r->maximum_speed * (1 + 1e-12),
              "never faster than the Rayleigh speed");
  return log.status();
}
