// Breathing (n = 0) mode of an unnotched, axially fixed tube under a
// suddenly applied internal pressure (doc/verification.md sections 3.1 and
// 3.2), run through Simulation like the executable, and read back from
// gauges.csv and statistics.csv:
//
// - frequency within 2% of f = (1 / 2 pi R) sqrt(E / (rho (1 - nu^2))) (the
//   fixed ends suppress the axial strain: plane strain along the axis), from
//   the upward crossings of the mean hoop strain over 3 periods;
// - peak hoop strain within 5% of 2 (1 - nu^2) p R / (E h): twice the static
//   hoop strain of the axially fixed thin tube (2 p R / (E h) is the
//   free-ends value, doc/verification.md section 3.2; (1 - nu^2) = 0.89 is
//   the plane-strain factor). 5%: the 64-sided polygonal wall, the thick-wall
//   (Lame) correction of order h / 2R ~ 2% and the sampling of the peak at
//   the time step (~1/600 of a period) together stay below that;
// - energy: |kinetic + internal - external| stays below 0.5% of the peak
//   external work over the run (issue 4), the central-difference scheme
//   conserving energy to O(dt^2) with no damping.
//
// The tube: 10 mm long section of the experiment's tube (OD 41.3 mm, wall
// 0.89 mm), 2 cells through the wall, 2 mm cells along and around (64
// around), particles on the vertices: 1365 particles. A uniform breathing
// state is an exact solution of the axially fixed (or free) tube, so a
// short section suffices.
//
// Run with cell Gauss integration and with nodal integration
// (EFG/Integration = particles) with and without its stabilisation: the
// stabilised nodal run passes the same checks and follows the Gauss run's
// hoop strain history to 1% (RMS); without stabilisation the history is
// polluted by oscillating coefficient modes (more than 3%, 6% measured
// over 10 periods). The supports are spheres (2 x the longest edge, 4 mm:
// 151 particles expected per support): on the default ellipsoids (4 x 4 x
// 0.89 mm semi-axes, 33.5 particles) the unstabilised history stays within
// 0.1% of the Gauss run's over these 3.3 periods, so the pollution check
// needs the sphere. Same output on 1 and 2 ranks.

#include "explicit_test_tools.h"
#include "tests.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <fstream>
#include <iostream>
#include <meshfrac/application/parameters.h>
#include <meshfrac/application/simulation.h>
#include <sstream>

using namespace meshfrac;

namespace
{
  /// The EFG subsection text of an integration.
  std::string
  integration_input(const std::string &integration, const double alpha)
  {
    return "subsection EFG\n  set Support shape = sphere\n"
           "  set Integration = " + integration +
           "\n  set Stabilisation factor = " + std::to_string(alpha) +
           "\nend\nsubsection Fracture\n  set Enable = false\nend\n";
  }
} // namespace



int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;

  const double E = 69e9, rho = 2719, nu = 0.33, p = 1e6;
  const double outer_radius = 0.5 * 0.0413, h = 0.00089;
  const double R      = outer_radius - 0.5 * h;
  const double f      = std::sqrt(E / (rho * (1 - nu * nu))) / (2 * M_PI * R);
  const double period = 1 / f;

  // The hoop strain history of the cell Gauss run, the reference of the
  // nodal runs.
  std::vector<double> reference;
  for (const auto &[integration, alpha] : {std::make_pair("cell Gauss", 0.),
                                           std::make_pair("particles", 0.1),
                                           std::make_pair("particles", 0.)})
    {
      meshfrac_test::run_meshfrac(meshfrac_test::tube_section_input(
        p,
        "elastic",
        3.3 * period,
        "fixed ends",
        0,
        integration_input(integration, alpha)));
      const auto  gauges     = meshfrac_test::read_csv("result/gauges.csv");
      const auto  statistics = meshfrac_test::read_csv("result/statistics.csv");
      const auto &t = gauges[0], &strain = gauges[1];
      log << integration << ", stabilisation factor " << alpha << ":\n";
      if (reference.empty())
        reference = strain;
      else
        {
          // RMS difference of the hoop strain histories (same time steps:
          // the stable step does not depend on the integration).
          double difference = 0, norm = 0;
          for (unsigned int i = 0; i < strain.size(); ++i)
            {
              difference += std::pow(strain[i] - reference[i], 2);
              norm += std::pow(reference[i], 2);
            }
          const double rms = std::sqrt(difference / norm);
          log << std::fixed << std::setprecision(1)
              << "  RMS difference of the hoop strain from the cell Gauss "
                 "run "
              << 100 * rms << "%\n"
              << std::defaultfloat;
          if (alpha > 0)
            log.check(rms < 0.01,
                      "the stabilised nodal run follows the Gauss run to 1%");
          else
            {
              log.check(rms > 0.03,
                        "without stabilisation the history is polluted");
              continue;
            }
        }
      // Mean over whole periods, then the upward crossings of the mean.
      double       peak = 0, sum = 0;
      unsigned int n = 0;
      for (unsigned int i = 0; i < t.size(); ++i)
        {
          peak = meshfrac_test::nan_max(peak, strain[i]);
          if (t[i] <= 3 * period)
            {
              sum += strain[i];
              ++n;
            }
        }
      const double        mean = sum / n;
      std::vector<double> crossings;
      for (unsigned int i = 1; i < t.size(); ++i)
        if (strain[i - 1] < mean && strain[i] >= mean)
          crossings.push_back(t[i - 1] + (mean - strain[i - 1]) /
                                           (strain[i] - strain[i - 1]) *
                                           (t[i] - t[i - 1]));
      const double measured_period =
        crossings.size() > 1 ?
          (crossings.back() - crossings.front()) / (crossings.size() - 1) :
          0;
      const double frequency_error = (1 / measured_period - f) / f;
      const double peak_expected   = 2 * (1 - nu * nu) * p * R / (E * h);

      // Energy balance over the run, relative to the peak external work.
      double worst = 0, max_external = 0;
      for (unsigned int i = 0; i < statistics[0].size(); ++i)
        {
          worst = meshfrac_test::nan_max(
            worst,
            std::abs(statistics[3][i] + statistics[4][i] - statistics[6][i]));
          max_external = meshfrac_test::nan_max(max_external, statistics[6][i]);
        }

      log << std::setprecision(3) << "closed-form frequency " << f / 1e3
          << " kHz, measured " << 1 / measured_period / 1e3 << " kHz over "
          << crossings.size() - 1 << " periods: relative error "
          << std::setprecision(1) << std::fixed << 100 * frequency_error
          << "%\n"
          << std::defaultfloat << std::setprecision(3)
          << "peak hoop strain [microstrain] " << peak * 1e6
          << ", 2 (1 - nu^2) p R / (E h) = " << peak_expected * 1e6
          << ", ratio " << peak / peak_expected << '\n'
          << "energy balance error / peak external work < 0.1%: "
          << (worst / max_external < 1e-3 ? "yes" : "no") << '\n';
      std::cout << "frequency error " << frequency_error << ", peak ratio "
                << peak / peak_expected << ", energy error "
                << worst / max_external << ", peak external work "
                << max_external << " J\n";
      log.check(crossings.size() >= 3, "at least 2 periods measured");
      log.check(std::abs(frequency_error) < 0.02, "frequency within 2%");
      log.check(std::abs(peak / peak_expected - 1) < 0.05,
                "peak hoop strain within 5%");
      log.check(worst < 5e-3 * max_external,
                "energy conserved to 0.5% of the peak energy");
    }
  return log.status();
}
