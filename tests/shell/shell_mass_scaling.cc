// Selective mass scaling of the explicit Mindlin shell (Explicit dynamics/
// Mass scaling time step, doc/shell.md "Mass scaling"), on the breathing
// tube section of shell_breathing (10 mm of the experiment's tube, 2 mm
// cells, elastic, axially fixed ends, 1 MPa applied suddenly), three runs:
//
// - physical masses: the reference period T0 and step dt0 (gauges.csv has
//   a row every step);
// - a scaling step dt0 / 2, below every element's own: no element is
//   scaled (mass_scaled_elements 0) and the gauge is the reference's to
//   round-off, 1e-9 of its peak (bitwise on 1 rank; on 2 ranks two runs in
//   one process need not partition the cells alike, which changes the
//   order of the sums);
// - a scaling step 3 dt0: every element (all alike) gets 9 times its mass,
//   so added_mass_fraction is 8 (within 2e-3: each element gets
//   9 omega_e^2 / omega_max^2, and omega_e^2 differs by about 1e-4 between
//   the cells around the circle, its three gmsh arcs being divided
//   separately: 9e-4), the
//   run takes a third of the steps, and the
//   breathing period, 2 pi R sqrt(rho (1 - nu^2) / E), grows as the square
//   root of the mass: T / T0 = sqrt(1 + added_mass_fraction) within 1% (the
//   crossings of 3 periods; the reference matches the closed form to 0.03%,
//   shell_breathing, and the central difference adds (omega dt)^2 / 24,
//   4e-4 at 1/80 of a period per step). The energy balance holds with the
//   scaled masses (error below 1e-3, as at the physical ones).
//
// Same output on 1 and 2 ranks.

#include "shell_explicit_test_tools.h"
#include "tests.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace
{
  struct Run
  {
    std::vector<double> strain;
    double              time_step;
    double              period;
    double              steps;
    double              added_mass_fraction;
    double              scaled_elements;
    double              cells;
    double              energy_error;
  };

  /// The breathing section to @p end_time with Mass scaling time step
  /// @p scaling_step (0: none).
  Run
  breathing(const double end_time, const double scaling_step)
  {
    std::ostringstream extra;
    extra << std::setprecision(17)
          << "subsection Explicit dynamics\n  set Mass scaling time step = "
          << scaling_step << "\nend\n";
    meshfrac_test::run_meshfrac(
      meshfrac_test::shell_tube_section_input(1e6, end_time) + extra.str());
    const auto   gauges = meshfrac_test::read_csv("result/gauges.csv");
    const auto  &t = gauges[0], &strain = gauges[1];
    double       sum = 0;
    unsigned int n   = 0;
    for (unsigned int i = 0; i < t.size(); ++i)
      if (t[i] <= end_time / 1.1)
        {
          sum += strain[i];
          ++n;
        }
    const auto crossings =
      meshfrac_test::upward_crossings(t, strain, sum / n);
    const double scaled = meshfrac_test::summary_entry("mass_scaled_elements");
    return {strain,
            t[2] - t[1],
            (crossings.back() - crossings.front()) / (crossings.size() - 1),
            meshfrac_test::summary_entry("steps"),
            scaling_step > 0 ?
              meshfrac_test::summary_entry("added_mass_fraction") :
              0,
            std::isnan(scaled) ? 0 : scaled,
            meshfrac_test::summary_entry("n_cells"),
            meshfrac_test::summary_entry("energy_error")};
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;

  const double period = meshfrac_test::axially_fixed_breathing_period();
  const Run    reference = breathing(3.3 * period, 0);
  const double dt0       = reference.time_step;
  const Run    below     = breathing(3.3 * period, 0.5 * dt0);
  const Run    scaled    = breathing(3 * 3.3 * period, 3 * dt0);

  double difference = 0, peak = 0;
  for (unsigned int i = 0; i < reference.strain.size(); ++i)
    {
      difference =
        std::max(difference, std::abs(below.strain[i] - reference.strain[i]));
      peak = std::max(peak, std::abs(reference.strain[i]));
    }
  const double ratio    = scaled.period / reference.period;
  const double expected = std::sqrt(1 + scaled.added_mass_fraction);
  log << std::setprecision(4) << "physical masses: " << reference.steps
      << " steps, period " << 1e6 * reference.period
      << " us (closed form " << 1e6 * period << " us)\n"
      << "scaling step dt0 / 2: " << below.scaled_elements
      << " elements scaled, gauge "
      << (difference < 1e-9 * peak ? "the reference's" : "different")
      << '\n'
      << "scaling step 3 dt0: " << scaled.scaled_elements << " of "
      << scaled.cells << " elements scaled, added mass fraction "
      << std::setprecision(5) << scaled.added_mass_fraction
      << std::setprecision(4) << ", " << scaled.steps
      << " steps for 3 x the time, period / reference " << ratio
      << ", sqrt(1 + added) " << expected << ", energy error "
      << std::setprecision(1) << std::scientific << scaled.energy_error
      << '\n';
  std::cout << "ratio " << ratio << " expected " << expected << '\n';
  log.check(below.scaled_elements == 0 &&
              below.strain.size() == reference.strain.size() &&
              difference < 1e-9 * peak,
            "below every element's step nothing changes");
  log.check(scaled.scaled_elements == scaled.cells,
            "at 3 dt0 every element is scaled");
  log.check(std::abs(scaled.added_mass_fraction - 8) < 2e-3,
            "added mass fraction (3 dt0 / dt0)^2 - 1 = 8 within 2e-3");
  log.check(std::abs(scaled.steps - reference.steps) <= 1,
            "three times the time in the same number of steps");
  log.check(std::abs(ratio / expected - 1) < 0.01,
            "period grows as sqrt(1 + added mass fraction) within 1%");
  log.check(scaled.energy_error < 1e-3, "energy balance within 1e-3");
  return log.status();
}
