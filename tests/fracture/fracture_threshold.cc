// No breaking below the threshold (issue 7): the unnotched, axially fixed
// 10 mm tube section (explicit_test_tools.h), elastic, internal pressure
// p = 10 MPa ramped over 4 breathing periods (quasi-static: the residual
// oscillation of a ramp of whole periods vanishes) and held for half a
// period. Equilibrium gives the mean hoop stress through the wall exactly,
// sigma_m = p a / h (a the inner radius); the hoop stress is the max
// principal stress (radial ~ -p/2, axial nu (sigma_r + sigma_theta)), and
// the smoothed stress of the criterion is close to the wall mean (the Lame
// gradient across the wall is +-2%, the remaining dynamic overshoot below
// 2%). Checks:
//
// - critical stress sigma_m / 0.9: not a single bond breaks;
// - critical stress sigma_m / 1.1: bonds break (the criterion is live).
//
// The same for the Mindlin shell reference (Solver/Method = Mindlin shell)
// and its element erosion (statistics.csv's broken_bonds column holds the
// eroded elements): its mid-surface carries the pressure's resultant
// p a / R, so its membrane hoop stress is p a / h as well, and the
// criterion is evaluated at every through-thickness point (the bending
// stresses of the axially fixed, radially free section stay below 1%).
//
// Criterion = stress or plastic strain fails a point at whichever critical
// value it reaches first:
//
// - elastic (no plastic strain): bonds break at 1.1 x the critical stress
//   as with the stress criterion;
// - Zhou viscoplastic at p = 20 MPa ramped the same way (hoop stress
//   444 MPa, beyond yield) with a critical stress out of reach (100 x
//   yield), against the plastic strain eps_ref of the quasi-static section
//   computed here: the stresses are statically determined (sigma_theta =
//   p a / h, sigma_r = -p / 2 through-wall means, sigma_z = (sigma_theta +
//   sigma_r) / 2 of plastic flow at fixed ends), so sigmabar =
//   (sqrt(3) / 2) (p a / h + p / 2) = 393 MPa at 20 MPa follows the
//   pressure history, and the Zhou law epsbar_dot = epsdot0 (sigmabar /
//   g(epsbar, T))^m with adiabatic heating (Taylor-Quinney 0.9) integrates
//   to eps_ref = 0.029 at the end of the run (forward Euler, 1 ns steps;
//   0.020 at the end of the ramp). The plastic strain is 14 times as
//   sensitive as the stress (1 / N, N = 0.07; 0.016 and 0.051 at -4% and
//   +4% stress), and the section's stress is the wall mean only to the Lame
//   gradient (+-2%) and the dynamic residue (2%), so the bounds are a
//   factor 2 (+-5% in stress): with the critical plastic strain at 2 eps_ref
//   no bond breaks, at eps_ref / 2 bonds break, and the largest plastic
//   strain of the section's points (summary.json's
//   peak_equivalent_plastic_strain at the end; the plastic strain of a
//   point never decreases, so that is its largest over time) lies between
//   them (measured 0.0195 = 0.67 eps_ref: 2.7% less stress than the wall
//   mean). That catches a plastic strain off by more than a factor 2 (the
//   elastic strain 0.006 read instead, strains in percent, a flow rule
//   without hardening or rate).

#include "explicit_test_tools.h"
#include "tests.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <meshfrac/material/flow_stress.h>
#include <meshfrac/material/material_parameters.h>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;
  log << std::fixed << std::setprecision(4);

  const double E = 69e9, rho = 2719, p = 10e6, yield = 275e6;
  const double outer_radius = 0.5 * 0.0413, h = 0.00089;
  const double a       = outer_radius - h;
  const double R       = outer_radius - 0.5 * h;
  const double period  = 2 * M_PI * R / std::sqrt(E / rho);
  const double sigma_m = p * a / h;

  // The broken bonds (or eroded elements) at the end of the run of the
  // section at @p pressure with @p material, @p fracture the parameter
  // text of subsection Fracture, with Solver/Method = @p method; the
  // paper's propagation (the criterion alone: this is its threshold).
  const auto broken_bonds = [&](const double       pressure,
                                const std::string &material,
                                const std::string &fracture,
                                const std::string &method) {
    meshfrac_test::run_meshfrac(
      meshfrac_test::tube_section_input(
        pressure, material, 4.5 * period, "fixed ends", 4 * period) +
      "subsection Fracture\n  set Propagation = stress\n" + fracture + "end\n" +
      "subsection Solver\n  set Method = " + method + "\nend\n");
    const auto statistics = meshfrac_test::read_csv("result/statistics.csv");
    return statistics[7].back();
  };
  const auto entry = [](const std::string &name, const double value) {
    std::ostringstream text;
    text << std::setprecision(17) << "  set " << name << " = " << value << '\n';
    return text.str();
  };
  // The critical stress at sigma_m / load_fraction.
  const auto stress_threshold = [&](const double load_fraction) {
    return entry("Critical stress factor", sigma_m / load_fraction / yield);
  };

  log << "mean hoop stress p a / h [MPa]: " << sigma_m / 1e6 << '\n';
  for (const std::string method : {"EFG", "Mindlin shell"})
    {
      const std::string what =
        method == "EFG" ? "broken bonds" : "eroded elements";
      const double below =
        broken_bonds(p, "elastic", stress_threshold(0.9), method);
      log << method << ": " << what
          << " at 0.9 x the critical stress: " << below << '\n';
      log.check(below == 0, "nothing breaks below the threshold");
      const double above =
        broken_bonds(p, "elastic", stress_threshold(1.1), method);
      log.check(above > 0, what + " at 1.1 x the critical stress");
    }

  const std::string either = "  set Criterion = stress or plastic strain\n";
  const double      elastic_above =
    broken_bonds(p, "elastic", either + stress_threshold(1.1), "EFG");
  log << "stress or plastic strain, elastic, at 1.1 x the critical stress: "
      << (elastic_above > 0 ? "bonds break" : "nothing breaks") << '\n';
  log.check(elastic_above > 0, "the stress part of the criterion is live");

  // The Zhou section at p_plastic with the stress out of reach and the
  // critical plastic strain @p critical_strain (1: out of reach too).
  const double p_plastic     = 20e6;
  const auto   plastic_bonds = [&](const double critical_strain) {
    return broken_bonds(p_plastic,
                        "Zhou viscoplastic",
                        either + entry("Critical stress factor", 100) +
                          entry("Critical plastic strain", critical_strain),
                        "EFG");
  };
  // eps_ref: the Zhou law under the statically determined equivalent
  // stress of the quasi-static section (see above).
  const meshfrac::Material::MaterialParameters zhou;
  const meshfrac::Material::FlowStress         g(zhou);
  double eps_ref = 0, temperature = zhou.initial_temperature;
  for (double t = 0, dt = 1e-9; t < 4.5 * period; t += dt)
    {
      const double pressure  = p_plastic * std::min(t / (4 * period), 1.);
      const double sigmabar  = std::sqrt(3.) / 2 * pressure * (a / h + 0.5);
      const double increment = zhou.reference_strain_rate *
                               std::pow(sigmabar / g(eps_ref, temperature),
                                        zhou.rate_sensitivity_exponent) *
                               dt;
      eps_ref += increment;
      temperature += zhou.taylor_quinney_coefficient * sigmabar * increment /
                     (zhou.density * zhou.specific_heat);
    }

  const double none = plastic_bonds(1);
  const double peak =
    meshfrac_test::summary_entry("peak_equivalent_plastic_strain");
  log << "Zhou at " << p_plastic / 1e6
      << " MPa: hoop stress p a / h [MPa]: " << p_plastic * a / h / 1e6
      << ", quasi-static plastic strain eps_ref [%]: " << 100 * eps_ref
      << ", largest plastic strain of the section / eps_ref: "
      << std::setprecision(2) << peak / eps_ref << std::setprecision(4) << '\n';
  log.check(none == 0 && peak > eps_ref / 2 && peak < 2 * eps_ref,
            "the section yields as the quasi-static section does (factor "
            "2), nothing breaks with an unreachable critical plastic strain");
  const double strain_below = plastic_bonds(2 * eps_ref);
  log << "broken bonds with the critical plastic strain at 2 eps_ref: "
      << strain_below << '\n';
  log.check(strain_below == 0, "nothing breaks below the plastic threshold");
  log.check(plastic_bonds(eps_ref / 2) > 0, "bonds break at eps_ref / 2");
  return log.status();
}
