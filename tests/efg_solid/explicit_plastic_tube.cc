// Plastic work in the energy balance (issue 5, last item): the 10 mm tube
// section with fixed ends under a suddenly applied internal pressure of
// 10 MPa, Zhou viscoplastic Al 6061-T6. The elastic dynamic peak hoop
// stress would be ~2 p R / h = 450 MPa, well above sigma0 = 275 MPa, so
// the wall yields in the first half period:
//
// - statistics.csv shows plastic work > 1% of the internal
//   energy: a clear signal, not round-off; observed ~70%);
// - the plastic work is part of the internal-force work and cannot exceed
//   it: 0 < plastic_work < internal_energy at every row (stored elastic
//   energy = internal - plastic >= 0);
// - the balance kinetic + internal = external still holds to 0.5% of the
//   peak energy (plastic dissipation is a part of the internal work, so a
//   stress update that lost or created energy would show here);
// - the independent energy account (doc/theory.md section 1.6: the elastic
//   energy of the stresses plus the points' own plastic increments plus
//   kinetic energy against the external work, not an identity of the
//   scheme) closes to 0.5% of the peak energy at every row. Measured
//   0.134% (EFG) and 0.117% (shell); what a consistent law leaves is the
//   work balance's shadow term, the O(dt) booking of the plastic work and
//   the thermal expansion work of the plastic heating (together 0.28% in
//   explicit_energy_account's Zhou bar at the default Courant factor),
//   while a 1% stiffness error of the stress update adds ~1% of the stored
//   energy (about 0.3 of the peak here);
// - the tube keeps a permanent expansion: the hoop strain at the end of
//   the run exceeds the elastic static value (1 - nu^2) p R / (E h).
// Run over 30 us (about 1.2 breathing periods), with the EFG solver and
// with the Mindlin shell (Zhou model in plane stress at its 2 x 2 x 5
// points, issue 8). Same output on 1 and 2 ranks.

#include "explicit_test_tools.h"
#include "tests.h"

#include <cmath>
#include <iostream>
#include <string>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;

  const double E = 69e9, nu = 0.33, p = 10e6;
  const double R = 0.5 * 0.0413 - 0.5 * 0.00089, h = 0.00089;
  for (const std::string method : {"EFG", "Mindlin shell"})
    {
      meshfrac_test::run_meshfrac(meshfrac_test::tube_section_input(
        p,
        "Zhou viscoplastic",
        30e-6,
        "fixed ends",
        0,
        "subsection Solver\n  set Method = " + method + "\nend\n"));

      const auto statistics = meshfrac_test::read_csv("result/statistics.csv");
      const auto gauges     = meshfrac_test::read_csv("result/gauges.csv");
      const unsigned int n  = statistics[0].size();
      double             worst = 0, peak = 0;
      bool               bounded = true;
      for (unsigned int i = 0; i < n; ++i)
        {
          const double kinetic = statistics[3][i], internal = statistics[4][i],
                       plastic = statistics[5][i], external = statistics[6][i];
          worst = std::max(worst, std::abs(kinetic + internal - external));
          peak  = std::max({peak, kinetic, internal, external});
          bounded =
            bounded && plastic >= 0 && plastic <= internal * (1 + 1e-12);
        }
      const double account       = meshfrac_test::largest_account_error(
        statistics);
      const double plastic       = statistics[5][n - 1];
      const double internal      = statistics[4][n - 1];
      const double final_strain  = gauges[1].back();
      const double static_strain = (1 - nu * nu) * p * R / (E * h);

      std::cout << method << ": plastic work " << plastic << " J, internal "
                << internal << " J, energy error " << worst / peak
                << ", final hoop strain " << final_strain << " (elastic static "
                << static_strain << ")\n";
      log << method << ": plastic work / internal energy at the end: "
          << std::setprecision(2) << plastic / internal
          << ", largest account error " << std::setprecision(3)
          << 100 * account << "% of the peak energy\n";
      log.check(plastic > 0.01 * internal, "plastic work is positive");
      log.check(bounded, "0 <= plastic work <= internal energy at every row");
      log.check(worst < 5e-3 * peak,
                "energy balance with plastic work to 0.5% of the peak energy");
      log.check(account < 5e-3,
                "independent energy account to 0.5% of the peak energy");
      log.check(final_strain > static_strain, "permanent expansion");
    }
  return log.status();
}
