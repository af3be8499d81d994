// The central-difference integrator on independent oscillators
// m u'' + k u = F H(t) (suddenly applied force), distributed over the MPI
// ranks. For this scheme the discrete solution is known in closed form:
//   u_n = (F/k) (1 - cos(Omega t_n)),   sin(Omega dt / 2) = omega dt / 2,
// (the leapfrog recursion u_{n+1} - 2 u_n + u_{n-1} = dt^2 (F - k u_n)/m with
// the velocity-Verlet start u_1 = dt^2 F/(2m) has exactly this solution), so
// every full step is checked to round-off (1e-9 relative to the peak 2F/k).
// The
// peak hoop strain of the tube's breathing mode under a suddenly applied
// pressure, 2 p R/(E h), is this peak.
//
// Energies: the trapezoidal works are exact for this linear system
// (W_ext = F u, W_int = k u^2/2), and velocity Verlet conserves a shadow
// energy that differs from kinetic + internal by (omega dt)^2/4 of the
// potential energy: the relative balance error stays below (omega dt)^2/4.
//
// With a Courant factor above the stability limit (dt > 2/omega) the run
// must stop with the instability diagnostic.

#include "tests.h"
#include "time_integration/oscillators.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <meshfrac/time_integration/central_difference.h>

using namespace dealii;
using namespace meshfrac::TimeIntegration;
using meshfrac_test::Oscillators;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;

  Oscillators       system(6);
  const double      courant = 0.1;
  const double      dt      = courant * system.stable_time_step();
  CentralDifference integrator(system, {10.0, courant, 0.05});

  double max_error = 0, max_energy_error = 0, peak = 0;
  integrator.run([&](const CentralDifference::StepInfo &info) {
    // The last step is shortened to land on the end time: the closed form
    // (for a constant step) holds up to the step before it.
    if (info.step > 0 && std::abs(info.time_step - dt) > 1e-12 * dt)
      return;
    for (const auto i : system.owned)
      {
        const double omega = system.omega_of(i);
        const double Omega = 2 / dt * std::asin(0.5 * omega * dt);
        const double scale = 2 * system.force_of(i) / system.stiffness_of(i);
        const double exact = 0.5 * scale * (1 - std::cos(Omega * info.time));
        max_error =
          std::max(max_error, std::abs(info.displacement[i] - exact) / scale);
        if (i == 0)
          peak = std::max(peak, info.displacement[i] / scale);
      }
    max_energy_error = std::max(max_energy_error, info.energy.relative_error());
  });
  max_error        = Utilities::MPI::max(max_error, MPI_COMM_WORLD);
  peak             = Utilities::MPI::max(peak, MPI_COMM_WORLD);
  const double wdt = system.omega_of(system.n - 1) * dt;

  log << std::scientific << std::setprecision(4);
  log << "steps " << integrator.n_steps() << ", dt " << dt << ", omega_max dt "
      << wdt << '\n';
  // The deviation is round-off (~1e-14, different on 1 and 2 ranks): not
  // printed as a number, only against 1e-12.
  log << "largest deviation from the discrete closed form / peak: "
      << (max_error < 1e-12 ? "below 1e-12" : "ABOVE 1e-12") << '\n';
  log.check(max_error < 1e-9,
            "displacements follow the closed-form leapfrog solution");
  log << "peak of oscillator 0 / (2F/k): " << peak << '\n';
  log.check(std::abs(peak - 1) < 0.01, "peak response is twice the static one");
  // In percent with 5 significant digits, so that numdiff's absolute
  // tolerance 1e-6 compares all of them.
  log << "largest relative energy balance error [%]: " << std::fixed
      << std::setprecision(5) << 100 * max_energy_error << " (bound "
      << 100 * wdt * wdt / 4 << ")\n"
      << std::scientific << std::setprecision(4);
  log.check(max_energy_error < wdt * wdt / 4,
            "energy balance within (omega dt)^2/4");

  // Beyond the stability limit: 2.2 x the critical step.
  bool stopped = false;
  try
    {
      CentralDifference unstable(system, {10.0, 1.1, 0.05});
      unstable.run([](const CentralDifference::StepInfo &) {});
    }
  catch (const std::runtime_error &e)
    {
      const std::string message = e.what();
      stopped = message.find("the run is unstable") != std::string::npos;
    }
  log.check(stopped,
            "a run beyond the stability limit stops with the diagnostic");
  return log.status();
}
