#include <algorithm>
#include <cmath>
#include <deal.II/base/exceptions.h>
#include <meshfrac/material/hypoelastic_model.h>
#include <meshfrac/material/incremental_kinematics.h>
#include <meshfrac/material/power_law_flow.h>
#include <meshfrac/material/rate_independent_flow.h>

namespace meshfrac
{
  namespace Material
  {
    NoPlasticFlow::NoPlasticFlow(const MaterialParameters & /*parameters*/)
    {
    }



    double
    NoPlasticFlow::plastic_strain_increment(
      const double /*trial_stress*/,
      const double /*three_shear_modulus*/,
      const double /*equivalent_plastic_strain*/,
      const double /*temperature*/,
      const double /*time_step*/) const
    {
      return 0;
    }



    template <typename Flow>
    HypoelasticModel<Flow>::HypoelasticModel(
      const MaterialParameters &parameters)
      : elasticity(parameters)
      , flow(parameters)
      , heating_per_plastic_work(
          parameters.taylor_quinney_coefficient /
          (parameters.density * parameters.specific_heat))
      , initial_temperature(parameters.initial_temperature)
    {
    }



    template <typename Flow>
    void
    HypoelasticModel<Flow>::update(
      const double                                         time_step,
      const dealii::ArrayView<const dealii::Tensor<2, 3>> &old_deformation,
      const dealii::ArrayView<const dealii::Tensor<2, 3>> &new_deformation,
      const dealii::ArrayView<MaterialPointState>         &states,
      const dealii::ArrayView<dealii::Tensor<2, 3>>
                                      &first_piola_kirchhoff_stress,
      const dealii::ArrayView<double> &plastic_work_increment) const
    {
      const std::size_t n_points = states.size();
      AssertDimension(old_deformation.size(), n_points);
      AssertDimension(new_deformation.size(), n_points);
      AssertDimension(first_piola_kirchhoff_stress.size(), n_points);
      AssertDimension(plastic_work_increment.size(), n_points);

      for (std::size_t q = 0; q < n_points; ++q)
        {
          MaterialPointState         &state = states[q];
          const IncrementalKinematics step =
            hughes_winget_increment(old_deformation[q], new_deformation[q]);
          const dealii::Tensor<2, 3> rotated =
            step.rotation * dealii::Tensor<2, 3>(state.kirchhoff_stress) *
            dealii::transpose(step.rotation);

          const double temperature   = state.temperature;
          const double shear_modulus = elasticity.shear_modulus(temperature);
          const double bulk_modulus  = elasticity.bulk_modulus(temperature);

          const dealii::SymmetricTensor<2, 3> trial_deviator =
            dealii::deviator(dealii::symmetrize(rotated)) +
            2 * shear_modulus * dealii::deviator(step.strain_increment);
          const double trial_stress = von_mises_stress(trial_deviator);
          double       pressure_part =
            dealii::trace(rotated) / 3 +
            bulk_modulus * dealii::trace(step.strain_increment);

          const double increment =
            flow.plastic_strain_increment(trial_stress,
                                          3 * shear_modulus,
                                          state.equivalent_plastic_strain,
                                          temperature,
                                          time_step);
          double scale = 1, equivalent_stress = trial_stress;
          if (increment > 0)
            {
              equivalent_stress =
                std::max(trial_stress - 3 * shear_modulus * increment, 0.);
              scale = equivalent_stress / trial_stress;
            }
          const double plastic_work = equivalent_stress * increment;
          const double temperature_raise =
            heating_per_plastic_work * plastic_work;
          pressure_part -= 3 * bulk_modulus *
                           elasticity.thermal_expansion(temperature) *
                           temperature_raise;

          state.kirchhoff_stress =
            scale * trial_deviator +
            pressure_part * dealii::unit_symmetric_tensor<3>();
          state.equivalent_plastic_strain += increment;
          state.temperature += temperature_raise;
          plastic_work_increment[q] = plastic_work;
          first_piola_kirchhoff_stress[q] =
            dealii::Tensor<2, 3>(state.kirchhoff_stress) *
            dealii::transpose(dealii::invert(new_deformation[q]));
        }
    }



    template <typename Flow>
    double
    HypoelasticModel<Flow>::stored_energy_density(
      const MaterialPointState &state) const
    {
      const dealii::SymmetricTensor<2, 3> &tau = state.kirchhoff_stress;
      const dealii::SymmetricTensor<2, 3>  s    = dealii::deviator(tau);
      const double                         mean = dealii::trace(tau) / 3;
      return s * s /
               (4 * elasticity.shear_modulus(state.temperature)) +
             mean * mean / (2 * elasticity.bulk_modulus(state.temperature));
    }



    template <typename Flow>
    MaterialPointState
    HypoelasticModel<Flow>::initial_state() const
    {
      MaterialPointState state;
      state.temperature = initial_temperature;
      return state;
    }



    template <typename Flow>
    double
    HypoelasticModel<Flow>::dilatational_wave_speed(
      const double temperature) const
    {
      return elasticity.dilatational_wave_speed(temperature);
    }



    template <typename Flow>
    double
    HypoelasticModel<Flow>::max_dilatational_wave_speed(
      const dealii::ArrayView<const MaterialPointState> &states) const
    {
      // The speed depends on the temperature only, and most neighbouring
      // points share theirs (all of them in an elastic run): evaluate it
      // when the temperature changes.
      double speed = 0, temperature = 0, speed_at_temperature = 0;
      bool   first = true;
      for (const MaterialPointState &state : states)
        {
          if (first || state.temperature != temperature)
            {
              temperature = state.temperature;
              speed_at_temperature =
                elasticity.dilatational_wave_speed(temperature);
              first = false;
            }
          speed = std::max(speed, speed_at_temperature);
        }
      return speed;
    }



    template <typename Flow>
    double
    HypoelasticModel<Flow>::density() const
    {
      return elasticity.density();
    }



    template class HypoelasticModel<NoPlasticFlow>;
    template class HypoelasticModel<RateIndependentFlow>;
    template class HypoelasticModel<PowerLawFlow>;
  } // namespace Material
} // namespace meshfrac
