// The hoop strain on the notch line away from the notch
// (Geometry/Mesh/Slot sector, doc/theory.md section 2.8): a 50 mm section of
// the experiment's tube with a 5 mm notch at x = 40 mm (1 mm cells, nodal
// integration with ellipsoidal supports, the validation cases'), elastic,
// fixed ends, 1 MPa applied suddenly, to one breathing period. Gauges at
// x = 15 mm (22.5 mm before the notch's end, beyond the reach of its
// stress concentration: a few wall thicknesses) on the notch line (0 deg)
// and at 90 deg. Far from the notch the breathing is axisymmetric, so the
// first peaks must agree:
//
// - Slot sector = notch only (the row of the slot's cells widened beyond
//   the notch to the 1 mm of the others): the peaks at 0 and 90 deg agree
//   within 2% (a tube without notch reads its gauges around the circle
//   within 1%; the widening's remaining cells differ from the others by
//   the few per cent of their arc), and each is within 3% of the suddenly
//   loaded ring's 2 (1 - nu^2) p r_i / (E h) (explicit_breathing's 1 mm
//   budget);
// - Slot sector = whole tube (the 0.3 mm row along the tube): the notch
//   line reads at least 5% lower than 90 deg (measured -14%), the defect
//   the option removes.
//
// Same output on 1 and 2 ranks.

#include "explicit_test_tools.h"
#include "tests.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <string>

namespace
{
  /// The first peaks (the largest value over the run) of the gauges on
  /// the notch line and at 90 deg with Slot sector = @p sector.
  std::pair<double, double>
  peaks(const std::string &sector, const double end_time)
  {
    std::ostringstream input;
    input << std::setprecision(17) << "set Output directory = result\n"
          << "subsection Geometry\n  set Tube length = 0.05\n"
          << "  set Notch length = 0.005\n"
          << "  set Notch axial position = 0.04\n"
          << "  subsection Mesh\n    set Cell size = 1e-3\n"
          << "    set Far-field cell size = 0\n"
          << "    set Slot sector = " << sector << "\n  end\nend\n"
          << "subsection Solver\n  set End time = " << end_time << "\nend\n"
          << "subsection Material\n  set Model = elastic\nend\n"
          << "subsection Loading\n  set Model = constant pressure\n"
          << "  set Pressure = 1e6\nend\n"
          << "subsection Fracture\n  set Enable = false\nend\n"
          << "subsection Boundary conditions\n"
          << "  set Axial constraint = fixed ends\nend\n"
          << "subsection EFG\n  set Integration = particles\n"
          << "  set Support shape = ellipsoid\nend\n"
          << "subsection Output\n"
          << "  set Gauge points = line:0.015:0, side:0.015:90\nend\n"
          << "subsection Explicit dynamics\n"
          << "  set Progress interval = 100\nend\n";
    meshfrac_test::run_meshfrac(input.str());
    const auto gauges = meshfrac_test::read_csv("result/gauges.csv");
    return {*std::max_element(gauges[1].begin(), gauges[1].end()),
            *std::max_element(gauges[2].begin(), gauges[2].end())};
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;

  const double E = 69e9, nu = 0.33, p = 1e6, h = 0.00089;
  const double r_i  = 0.5 * 0.0413 - h;
  const double ring = 2 * (1 - nu * nu) * p * r_i / (E * h);
  const double end  = meshfrac_test::axially_fixed_breathing_period();

  const auto [line, side]             = peaks("notch only", end);
  const auto [whole_line, whole_side] = peaks("whole tube", end);
  log << std::setprecision(4) << "notch only: notch line " << line / ring
      << ", 90 deg " << side / ring
      << " of 2 (1 - nu^2) p r_i / (E h); line / side " << line / side
      << "\nwhole tube: notch line " << whole_line / ring << ", 90 deg "
      << whole_side / ring << "; line / side " << whole_line / whole_side
      << '\n';
  log.check(std::abs(line / side - 1) < 0.02,
            "notch only: the notch line reads the 90 deg peak within 2%");
  log.check(std::abs(line / ring - 1) < 0.03 &&
              std::abs(side / ring - 1) < 0.03,
            "notch only: both peaks within 3% of the ring's");
  log.check(whole_line / whole_side < 0.95,
            "whole tube: the notch line reads at least 5% low");
  return log.status();
}
