#include <algorithm>
#include <cmath>
#include <deal.II/base/exceptions.h>
#include <meshfrac/core/kernel_clones.h>
#include <meshfrac/core/lanes.h>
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
      const double /*temperature*/) const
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



    namespace
    {
      /// The points of the material update processed at once (one AVX-512
      /// register of Lanes).
      constexpr unsigned int chunk_width = 8;
      using Chunk                        = Lanes<chunk_width>;

      /// The elastic trial state of the points of a chunk (steps 1 and 2
      /// of HypoelasticModel).
      struct TrialChunk
      {
        /// F_{n+1}.
        dealii::Tensor<2, 3, Chunk> new_deformation;
        /// The trial deviator.
        dealii::SymmetricTensor<2, 3, Chunk> deviator;
        /// The trial pressure part (a third of the trace).
        Chunk pressure_part;
        /// The trial von Mises stress.
        Chunk equivalent_stress;
        /// G(T_n) and K(T_n).
        Chunk shear_modulus, bulk_modulus;
      };



      /// The point of lane @p lane of a chunk of @p n_points points: lanes
      /// beyond the last point repeat the first, so that every lane holds
      /// a valid point.
      inline unsigned int
      source_point(const unsigned int lane, const unsigned int n_points)
      {
        return lane < n_points ? lane : 0;
      }



      /// The tensors @p tensors[0, n_points) as the lanes of one.
      inline DEAL_II_ALWAYS_INLINE dealii::Tensor<2, 3, Chunk>
                                   load(const dealii::Tensor<2, 3> *tensors, const unsigned int n_points)
      {
        dealii::Tensor<2, 3, Chunk> result;
        for (unsigned int lane = 0; lane < chunk_width; ++lane)
          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int j = 0; j < 3; ++j)
              result[i][j].set(lane,
                               tensors[source_point(lane, n_points)][i][j]);
        return result;
      }



      /**
       * Steps 1 and 2 of HypoelasticModel for the points [0, @p n_points)
       * of the arrays (at most chunk_width): the increment, the rotated
       * stress and the elastic trial state.
       */
      MESHFRAC_KERNEL_CLONES void
      compute_trial_chunk(const ThermoelasticProperties &elasticity,
                          const dealii::Tensor<2, 3>    *old_deformation,
                          const dealii::Tensor<2, 3>    *new_deformation,
                          const MaterialPointState      *states,
                          const unsigned int             n_points,
                          TrialChunk                    &trial)
      {
        dealii::SymmetricTensor<2, 3, Chunk> old_stress;
        for (unsigned int lane = 0; lane < chunk_width; ++lane)
          {
            const MaterialPointState &state =
              states[source_point(lane, n_points)];
            for (unsigned int k = 0; k < 6; ++k)
              old_stress.access_raw_entry(k).set(
                lane, state.kirchhoff_stress.access_raw_entry(k));
            const ThermoelasticProperties::Moduli moduli =
              elasticity.moduli(state.temperature);
            trial.shear_modulus.set(lane, moduli.shear);
            trial.bulk_modulus.set(lane, moduli.bulk);
          }
        trial.new_deformation = load(new_deformation, n_points);
        const IncrementalKinematics<Chunk> step =
          hughes_winget_increment(load(old_deformation, n_points),
                                  trial.new_deformation);
        const dealii::Tensor<2, 3, Chunk> rotated =
          step.rotation * dealii::Tensor<2, 3, Chunk>(old_stress) *
          dealii::transpose(step.rotation);

        trial.deviator =
          dealii::deviator(dealii::symmetrize(rotated)) +
          2 * trial.shear_modulus * dealii::deviator(step.strain_increment);
        trial.equivalent_stress = von_mises_stress(trial.deviator);
        trial.pressure_part =
          dealii::trace(rotated) / 3 +
          trial.bulk_modulus * dealii::trace(step.strain_increment);
      }



      /**
       * The end of step 2 for the points [0, @p n_points): the Kirchhoff
       * stress @p scale times the trial deviator plus @p pressure_part
       * times I, and the first Piola-Kirchhoff stress tau F^{-T}.
       */
      MESHFRAC_KERNEL_CLONES void
      store_stress_chunk(const TrialChunk     &trial,
                         const Chunk          &scale,
                         const Chunk          &pressure_part,
                         const unsigned int    n_points,
                         MaterialPointState   *states,
                         dealii::Tensor<2, 3> *first_piola_kirchhoff_stress)
      {
        const dealii::SymmetricTensor<2, 3, Chunk> stress =
          scale * trial.deviator +
          pressure_part * dealii::unit_symmetric_tensor<3, Chunk>();
        const dealii::Tensor<2, 3, Chunk> first_piola_kirchhoff =
          dealii::Tensor<2, 3, Chunk>(stress) *
          dealii::transpose(dealii::invert(trial.new_deformation));
        for (unsigned int lane = 0; lane < n_points; ++lane)
          {
            for (unsigned int k = 0; k < 6; ++k)
              states[lane].kirchhoff_stress.access_raw_entry(k) =
                stress.access_raw_entry(k)[lane];
            for (unsigned int i = 0; i < 3; ++i)
              for (unsigned int j = 0; j < 3; ++j)
                first_piola_kirchhoff_stress[lane][i][j] =
                  first_piola_kirchhoff[i][j][lane];
          }
      }
    } // namespace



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

      // The tensor algebra runs on chunks of points at once (Lanes: in each
      // lane bitwise the per-point formula); the flow rule, which iterates
      // at the points that flow, point by point.
      const auto &flow_step = flow.step(time_step);
      TrialChunk  trial;
      for (std::size_t begin = 0; begin < n_points; begin += chunk_width)
        {
          const unsigned int n =
            std::min<std::size_t>(chunk_width, n_points - begin);
          compute_trial_chunk(elasticity,
                              &old_deformation[begin],
                              &new_deformation[begin],
                              &states[begin],
                              n,
                              trial);
          Chunk scale, pressure_part;
          for (unsigned int lane = 0; lane < n; ++lane)
            {
              MaterialPointState &state         = states[begin + lane];
              const double        temperature   = state.temperature;
              const double        trial_stress  = trial.equivalent_stress[lane];
              const double        shear_modulus = trial.shear_modulus[lane];
              const double        increment =
                flow_step.plastic_strain_increment(
                  trial_stress,
                  3 * shear_modulus,
                  state.equivalent_plastic_strain,
                  temperature);
              double point_scale = 1, equivalent_stress = trial_stress;
              if (increment > 0)
                {
                  equivalent_stress =
                    std::max(trial_stress - 3 * shear_modulus * increment,
                             0.);
                  point_scale = equivalent_stress / trial_stress;
                }
              const double plastic_work = equivalent_stress * increment;
              const double temperature_raise =
                heating_per_plastic_work * plastic_work;
              scale.set(lane, point_scale);
              pressure_part.set(lane,
                                trial.pressure_part[lane] -
                                  3 * trial.bulk_modulus[lane] *
                                    elasticity.thermal_expansion(temperature) *
                                    temperature_raise);
              state.equivalent_plastic_strain += increment;
              state.temperature += temperature_raise;
              plastic_work_increment[begin + lane] = plastic_work;
            }
          store_stress_chunk(trial,
                             scale,
                             pressure_part,
                             n,
                             &states[begin],
                             &first_piola_kirchhoff_stress[begin]);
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
      const ThermoelasticProperties::Moduli moduli =
        elasticity.moduli(state.temperature);
      return s * s / (4 * moduli.shear) + mean * mean / (2 * moduli.bulk);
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
