// The one-cell notch strip of the Mindlin shell (Geometry/Mesh/Shell notch
// strip = one cell, doc/shell.md "The notch strip") keeps the slot's hoop
// compliance. Static linear shell (Solver/Analysis = static), elastic, 40 mm
// section of the experiment's tube with a 30 mm notch at mid-length, 2 mm
// cells, fixed ends, 1 MPa inside, three runs: no notch; the slot strip
// (0.3 mm wide, the ligament t_l = 0.33 mm); the one-cell strip (2 mm wide,
// t_s = w_s / (w / t_l + (w_s - w) / t) = 0.71 mm). The notch's share of the
// strain energy, dU = U(notch) - U(no notch), against the closed form of the
// membrane field:
//
// - the hoop force N = p r_i (the pressure's resultant on the mid-surface)
//   stretches the strip by delta = (1 - nu^2) N / E (w / t_l - w / t) more
//   than the wall it replaces (plane strain along the axis: fixed ends), so
//   the membrane field stores dU_m = N delta L_n / 2 more. That field is
//   statically admissible, so by the minimum of the complementary energy
//   dU <= dU_m: the ring's bending and the wall beyond the notch's ends
//   restrain the opening. 1% over the bound allowed: the slot's mesh divides
//   the circle differently from the unnotched one (their faceting errors,
//   0.2% of U each, differ by about 1e-4 of U, 3% of dU).
// - the one-cell strip's dU within 10% of the slot strip's: the strip
//   spreads the same compliance over a wider arc, so the ring bends a
//   little differently; a cell-wide strip of the ligament's thickness would
//   give 6.7 times the slot's dU, one of the wall's thickness none.
//
// Same output on 1 and 2 ranks.

#include "explicit_test_tools.h"
#include "tests.h"

#include <cmath>
#include <iomanip>
#include <string>

namespace
{
  /// The strain energy of the static shell run with Notch length @p notch
  /// and Shell notch strip @p strip.
  double
  strain_energy(const double notch, const std::string &strip)
  {
    std::ostringstream input;
    input << "set Output directory = result\n"
          << "subsection Geometry\n  set Tube length = 0.04\n"
          << "  set Notch length = " << notch << "\n"
          << "  set Notch axial position = 0.02\n"
          << "  subsection Mesh\n    set Cell size = 2e-3\n"
          << "    set Far-field cell size = 0\n"
          << "    set Shell notch strip = " << strip << "\n  end\nend\n"
          << "subsection Solver\n  set Method = Mindlin shell\n"
          << "  set Analysis = static\n  set End time = 1\nend\n"
          << "subsection Material\n  set Model = elastic\nend\n"
          << "subsection Loading\n  set Model = constant pressure\n"
          << "  set Pressure = 1e6\nend\n"
          << "subsection Boundary conditions\n"
          << "  set Axial constraint = fixed ends\nend\n";
    meshfrac_test::run_meshfrac(input.str());
    return meshfrac_test::summary_entry("strain_energy");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;

  const double E = 69e9, nu = 0.33, p = 1e6, t = 0.00089, t_l = 0.00033;
  const double w = 0.0003, L_n = 0.03, r_i = 0.5 * 0.0413 - t;
  const double N     = p * r_i;
  const double delta = (1 - nu * nu) * N / E * (w / t_l - w / t);
  const double dU_m  = 0.5 * N * delta * L_n;

  const double plain    = strain_energy(0, "slot");
  const double dU_slot  = strain_energy(L_n, "slot") - plain;
  const double dU_cell  = strain_energy(L_n, "one cell") - plain;
  log << std::setprecision(4) << "membrane field: dU_m = " << 1e6 * dU_m
      << " uJ\n"
      << "slot strip: dU = " << 1e6 * dU_slot << " uJ, " << dU_slot / dU_m
      << " of dU_m\n"
      << "one-cell strip: dU = " << 1e6 * dU_cell << " uJ, "
      << dU_cell / dU_m << " of dU_m, " << dU_cell / dU_slot
      << " of the slot's\n";
  log.check(dU_slot > 0 && dU_slot <= 1.01 * dU_m,
            "slot strip: 0 < dU <= dU_m (complementary energy)");
  log.check(dU_cell > 0 && dU_cell <= 1.01 * dU_m,
            "one-cell strip: 0 < dU <= dU_m (complementary energy)");
  log.check(std::abs(dU_cell / dU_slot - 1) < 0.1,
            "one-cell strip: the slot's dU within 10%");
  return log.status();
}
