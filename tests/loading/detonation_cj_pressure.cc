// The CJ state of the default gas follows the initial pressure: U_CJ and
// P_CJ of the two-gamma model with the default (equilibrium fit) gamma2, W2
// and q within 0.5% (the requirement) of the equilibrium CJ state of
// C2H4 + 3 O2 at T1 = 295 K at 80, 100, 130, 140 and 180 kPa. The reference
// values are hard-coded here from the independent equilibrium computation
// scripts/cj_equilibrium.py (GRI-Mech 3.0 thermodynamics, ten product
// species in chemical equilibrium, CJ point as the minimum speed on the
// equilibrium Hugoniot; table in doc/detonation.md; the same script agrees
// with the GRI-Mech 3.0 rows of doc/theory.md section 7 within 0.08%). 130
// kPa lies between two rows of the fit table, so it checks the
// interpolation in ln p1 as well. The fit reproduces these values to about
// 1e-5, so the errors are printed to 0.01%.
//
// The parameter entries: a number given for Product gamma, Product molar
// mass and Heat release is a constant at every p1, as before the fit (the
// previous default constants give U_CJ = 2388.1 m/s at 80 and 180 kPa
// alike); the keyword "equilibrium fit" is the default; the fit refuses an
// initial pressure outside its range with a one-line message; a value that
// is neither a number nor the keyword is a pattern error.

#include "tests.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <meshfrac/core/input_error.h>
#include <meshfrac/core/parameter_file.h>
#include <meshfrac/loading/two_gamma_gas.h>
#include <string>

namespace
{
  /// Gas/... read from a parameter file with @p text, or the error message.
  std::string
  read_gas(const std::string                &text,
           meshfrac::Loading::GasParameters &gas)
  {
    dealii::ParameterHandler prm;
    meshfrac::Loading::GasParameters::declare(prm);
    const std::string filename = "gas.prm";
    std::ofstream(filename) << text;
    try
      {
        meshfrac::parse_parameter_file(prm, filename);
        gas.parse(prm, "Gas");
        meshfrac::Loading::TwoGammaGas{gas};
      }
    catch (const meshfrac::InputError &e)
      {
        return e.what();
      }
    return "no error";
  }
} // namespace

int
main()
{
  using namespace meshfrac::Loading;
  meshfrac_test::Log log;
  log << std::fixed;

  // p1 [Pa], U_CJ [m/s], P_CJ [Pa], T_CJ [K] of scripts/cj_equilibrium.py.
  struct Reference
  {
    double p1, U, P, T;
  };
  for (const Reference &ref : {Reference{80e3, 2363.86, 2.68171e6, 3889.7},
                               Reference{100e3, 2374.60, 3.38009e6, 3937.2},
                               Reference{130e3, 2387.24, 4.43707e6, 3994.0},
                               Reference{140e3, 2390.82, 4.79149e6, 4010.2},
                               Reference{180e3, 2402.93, 6.21781e6, 4065.8}})
    {
      GasParameters parameters;
      parameters.initial_pressure = ref.p1;
      const CJState cj            = TwoGammaGas(parameters).chapman_jouguet();
      const double  error_U       = cj.detonation_speed / ref.U - 1;
      const double  error_P       = cj.pressure / ref.P - 1;
      log << std::setprecision(0) << "p1 = " << 1e-3 * ref.p1
          << " kPa: U_CJ = " << cj.detonation_speed << " m/s (error "
          << std::setprecision(2) << 100 * error_U
          << "%), P_CJ = " << std::setprecision(3) << 1e-6 * cj.pressure
          << " MPa (error " << std::setprecision(2) << 100 * error_P
          << "%)\n";
      log.check(std::abs(error_U) < 0.005 && std::abs(error_P) < 0.005,
                "U_CJ and P_CJ within 0.5% of the equilibrium");
    }

  // Numbers are constants at every p1: the constants of the previous
  // default (one fit for all pressures).
  {
    GasParameters constant;
    constant.product_gamma      = 1.1396;
    constant.product_molar_mass = 0.02278;
    constant.heat_release       = 9.582e6;
    constant.initial_pressure   = 80e3;
    const double U80 = TwoGammaGas(constant).chapman_jouguet().detonation_speed;
    constant.initial_pressure = 180e3;
    const double U180 =
      TwoGammaGas(constant).chapman_jouguet().detonation_speed;
    log << std::setprecision(1) << "constant gamma2, W2, q: U_CJ = " << U80
        << " m/s at 80 kPa, " << U180 << " m/s at 180 kPa\n";
    log.check(std::abs(U180 / U80 - 1) < 1e-12,
              "numbers: U_CJ independent of p1");
  }

  // The entries.
  {
    GasParameters gas;
    log << "defaults: " << read_gas("", gas) << '\n';
    log.check(!gas.product_gamma && !gas.product_molar_mass &&
                !gas.heat_release,
              "default Product gamma, Product molar mass, Heat release: "
              "equilibrium fit");
    log << "numbers: "
        << read_gas("subsection Gas\n  set Initial pressure = 5e5\n"
                    "  set Product gamma = 1.2\n"
                    "  set Product molar mass = 0.023\n"
                    "  set Heat release = 9e6\nend\n",
                    gas)
        << '\n';
    log.check(gas.product_gamma == 1.2 && gas.product_molar_mass == 0.023 &&
                gas.heat_release == 9e6,
              "numbers are read as numbers (at any p1)");
    log << "out of range: "
        << read_gas("subsection Gas\n  set Initial pressure = 5e5\nend\n",
                    gas)
        << '\n';
    log << "bad value: "
        << read_gas("subsection Gas\n  set Heat release = equilibrium\nend\n",
                    gas)
        << '\n';
    std::remove("gas.prm");
  }
  return log.status();
}
