#include <algorithm>
#include <cmath>
#include <meshfrac/material/thermoelastic_properties.h>

namespace meshfrac
{
  namespace Material
  {
    ThermoelasticProperties::ThermoelasticProperties(
      const MaterialParameters &parameters)
      : youngs_modulus_0(parameters.youngs_modulus)
      , youngs_modulus_linear(parameters.youngs_modulus_linear_coefficient)
      , youngs_modulus_quadratic(
          parameters.youngs_modulus_quadratic_coefficient)
      , poissons_ratio_0(parameters.poissons_ratio)
      , poissons_ratio_slope(parameters.poissons_ratio_coefficient)
      , thermal_expansion_0(parameters.thermal_expansion)
      , thermal_expansion_slope(parameters.thermal_expansion_coefficient)
      , reference_temperature(parameters.reference_temperature)
      , reference_density(parameters.density)
      , reference_moduli(moduli_formula(reference_temperature))
    {
    }



    double
    ThermoelasticProperties::dilatational_wave_speed(
      const double temperature) const
    {
      const Moduli at_temperature = moduli(temperature);
      return std::sqrt((at_temperature.bulk + 4. / 3. * at_temperature.shear) /
                       reference_density);
    }



    double
    ThermoelasticProperties::density() const
    {
      return reference_density;
    }
  } // namespace Material
} // namespace meshfrac
