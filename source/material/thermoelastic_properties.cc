#include <algorithm>
#include <cmath>
#include <meshfrac/material/thermoelastic_properties.h>

namespace meshfrac
{
  namespace Material
  {
    namespace
    {
      /// Lower bound of E(T) as a fraction of E0 (see the class comment).
      constexpr double minimum_modulus_fraction = 0.01;
      /// Upper bound of nu(T).
      constexpr double maximum_poissons_ratio = 0.49;
    } // namespace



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
    {
    }



    double
    ThermoelasticProperties::youngs_modulus(const double temperature) const
    {
      const double dT = temperature - reference_temperature;
      return std::max(youngs_modulus_0 - youngs_modulus_linear * dT -
                        youngs_modulus_quadratic * dT * dT,
                      minimum_modulus_fraction * youngs_modulus_0);
    }



    double
    ThermoelasticProperties::poissons_ratio(const double temperature) const
    {
      return std::min(poissons_ratio_0 +
                        poissons_ratio_slope *
                          (temperature - reference_temperature),
                      maximum_poissons_ratio);
    }



    double
    ThermoelasticProperties::shear_modulus(const double temperature) const
    {
      return youngs_modulus(temperature) /
             (2 * (1 + poissons_ratio(temperature)));
    }



    double
    ThermoelasticProperties::bulk_modulus(const double temperature) const
    {
      return youngs_modulus(temperature) /
             (3 * (1 - 2 * poissons_ratio(temperature)));
    }



    double
    ThermoelasticProperties::thermal_expansion(const double temperature) const
    {
      return thermal_expansion_0 +
             thermal_expansion_slope * (temperature - reference_temperature);
    }



    double
    ThermoelasticProperties::dilatational_wave_speed(
      const double temperature) const
    {
      return std::sqrt(
        (bulk_modulus(temperature) + 4. / 3. * shear_modulus(temperature)) /
        reference_density);
    }



    double
    ThermoelasticProperties::density() const
    {
      return reference_density;
    }
  } // namespace Material
} // namespace meshfrac
