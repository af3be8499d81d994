#include <algorithm>
#include <cmath>
#include <meshfrac/loading/two_gamma_gas.h>

namespace meshfrac
{
  namespace Loading
  {
    TwoGammaGas::TwoGammaGas(const GasParameters &parameters)
      : gas(parameters)
      , products(parameters.product_constants())
      , R1(universal_gas_constant / parameters.reactant_molar_mass)
      , R2(universal_gas_constant / products.molar_mass)
      , cv1(R1 / (parameters.reactant_gamma - 1))
      , cv2(R2 / (products.gamma - 1))
    {
    }



    double
    TwoGammaGas::initial_density() const
    {
      return gas.initial_pressure / (R1 * gas.initial_temperature);
    }



    const GasParameters &
    TwoGammaGas::parameters() const
    {
      return gas;
    }



    const ProductConstants &
    TwoGammaGas::product_constants() const
    {
      return products;
    }



    CJState
    TwoGammaGas::chapman_jouguet() const
    {
      const double g1   = gas.reactant_gamma;
      const double g2   = products.gamma;
      const double p1   = gas.initial_pressure;
      const double rho1 = initial_density();
      const double b    = p1 / rho1;
      const double c1sq = g1 * b;
      const double K    = g2 * g2 / (2 * (g2 * g2 - 1));

      const double A = K - 0.5;
      const double B = 2 * K * b - c1sq / (g1 - 1) - products.heat_release;
      const double C = K * b * b;
      // B < 0 for any positive heat release, so the larger root is
      // (-B + sqrt(B^2 - 4AC)) / (2A); with q = 0 the discriminant vanishes
      // and U = c1 (a sound wave).
      const double discriminant = std::max(B * B - 4 * A * C, 0.);
      const double U2           = (-B + std::sqrt(discriminant)) / (2 * A);

      CJState      cj;
      const double x       = g2 / (g2 + 1) * (1 + b / U2);
      cj.detonation_speed  = std::sqrt(U2);
      cj.pressure          = rho1 * U2 * x / g2;
      cj.density           = rho1 / x;
      cj.sound_speed       = cj.detonation_speed * x;
      cj.particle_velocity = cj.detonation_speed * (1 - x);
      cj.temperature       = cj.pressure / (cj.density * R2);
      cj.gamma             = g2;
      cj.plateau_sound_speed =
        (g2 + 1) / 2 * cj.sound_speed - (g2 - 1) / 2 * cj.detonation_speed;
      cj.plateau_pressure =
        cj.pressure *
        std::pow(cj.plateau_sound_speed / cj.sound_speed, 2 * g2 / (g2 - 1));
      cj.initial_pressure = p1;
      cj.initial_density  = rho1;
      return cj;
    }
  } // namespace Loading
} // namespace meshfrac
