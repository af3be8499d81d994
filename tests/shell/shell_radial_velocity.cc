// Loading/Initial radial velocity with the explicit Mindlin shell: the
// unnotched 10 mm section (shell_tube_section_input(): 2 mm cells, axially
// fixed ends, elastic), no pressure, every mid-surface vertex started at
// v0 = 1 m/s away from the axis. The section breathes freely: with the
// breathing frequency omega = 2 pi / T of the axially fixed tube
// (doc/verification.md section 3.1, axially_fixed_breathing_period()) the
// radius moves as u_r(t) = (v0 / omega) sin(omega t), so the hoop strain at the
// gauge is (v0 / (omega R)) sin(omega t). Checks, read back from gauges.csv and
// statistics.csv over 3.3 periods:
//
// - frequency within 1% of 1 / T (upward crossings of the mean; the
//   pressure-driven shell_breathing is at +0.03%);
// - peak hoop strain within 1% of v0 / (omega R) (the polygonal mid-surface
//   and the sampling of the peak at the gauge output times);
// - outwards first: at the first sample after T / 4 the hoop strain is
//   within 2% of +v0 / (omega R);
// - energy balance: the initial kinetic energy is the external work, and
//   K + W_int stays within (omega dt)^2 of it (relative to the peak
//   energy): the central difference conserves a shadow energy, and the
//   kinetic energy of the velocities at the whole steps differs from it by
//   O((omega dt)^2) over a period; a lost or doubled initial velocity would
//   be an error of order 1.
//
// Same output on 1 and 2 ranks.

#include "shell_explicit_test_tools.h"
#include "tests.h"

#include <algorithm>
#include <cmath>
#include <iomanip>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;

  const double v0 = 1, h = 0.00089;
  const double R      = 0.5 * 0.0413 - 0.5 * h;
  const double period = meshfrac_test::axially_fixed_breathing_period();
  const double omega  = 2 * M_PI / period;

  std::ostringstream velocity;
  velocity << "subsection Loading\n  set Initial radial velocity = " << v0
           << "\nend\n";
  meshfrac_test::run_meshfrac(
    meshfrac_test::shell_tube_section_input(0, 3.3 * period) + velocity.str());

  const auto  gauges = meshfrac_test::read_csv("result/gauges.csv");
  const auto &t = gauges[0], &strain = gauges[1];
  double      mean = 0;
  for (const double value : strain)
    mean += value / strain.size();
  const auto   crossings = meshfrac_test::upward_crossings(t, strain, mean);
  const double measured_period =
    crossings.size() > 1 ?
      (crossings.back() - crossings.front()) / (crossings.size() - 1) :
      0;
  const double frequency_error = period / measured_period - 1;
  const double peak      = *std::max_element(strain.begin(), strain.end());
  const double amplitude = v0 / (omega * R);
  const auto   quarter =
    std::lower_bound(t.begin(), t.end(), 0.25 * period) - t.begin();

  const auto  statistics = meshfrac_test::read_csv("result/statistics.csv");
  const auto &kinetic = statistics[3], &external = statistics[6],
             &energy_error = statistics[9];
  const double largest_error =
    *std::max_element(energy_error.begin(), energy_error.end());
  const double omega_dt = omega * statistics[2].back();

  log << std::fixed << std::setprecision(3) << "closed-form frequency "
      << 1e-3 / period << " kHz, measured " << 1e-3 / measured_period
      << " kHz over " << crossings.size() - 1 << " periods: relative error "
      << std::setprecision(2) << 100 * frequency_error << "%\n"
      << std::setprecision(4)
      << "peak hoop strain / (v0 / (omega R)): " << peak / amplitude << '\n'
      << "hoop strain at T / 4 / (v0 / (omega R)): "
      << strain[quarter] / amplitude << '\n'
      << "initial kinetic energy / external work: "
      << kinetic.front() / external.front() << '\n'
      << "largest energy error / (omega dt)^2: "
      << largest_error / (omega_dt * omega_dt) << '\n';
  log.check(crossings.size() >= 3, "at least 2 periods measured");
  log.check(std::abs(frequency_error) < 0.01, "frequency within 1%");
  log.check(std::abs(peak / amplitude - 1) < 0.01,
            "peak within 1% of v0 / (omega R)");
  log.check(strain[quarter] > 0.98 * amplitude, "outwards first");
  log.check(std::abs(kinetic.front() / external.front() - 1) < 1e-12 &&
              largest_error < omega_dt * omega_dt,
            "the initial kinetic energy is the external work, energy "
            "error below (omega dt)^2");
  return log.status();
}
