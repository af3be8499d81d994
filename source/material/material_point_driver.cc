#include <cmath>
#include <cstdio>
#include <deal.II/base/exceptions.h>
#include <deal.II/base/tensor.h>
#include <filesystem>
#include <fstream>
#include <meshfrac/core/input_error.h>
#include <meshfrac/material/material_point_driver.h>
#include <meshfrac/material/thermoelastic_properties.h>

namespace meshfrac
{
  namespace Material
  {
    namespace
    {
      using Type = LoadingPathParameters::Type;

      MaterialParameters
      with_heating(MaterialParameters material, const bool adiabatic)
      {
        if (!adiabatic)
          material.taylor_quinney_coefficient = 0;
        return material;
      }



      /// Rotation by @p angle about e3.
      dealii::Tensor<2, 3>
      spin(const double angle)
      {
        dealii::Tensor<2, 3> rotation;
        rotation[0][0] = rotation[1][1] = std::cos(angle);
        rotation[1][0]                  = std::sin(angle);
        rotation[0][1]                  = -rotation[1][0];
        rotation[2][2]                  = 1;
        return rotation;
      }



      /**
       * F_0 of the path at @p strain, with the logarithmic lateral
       * stretches @p lateral (used by uniaxial stress only).
       */
      dealii::Tensor<2, 3>
      path_deformation(const Type    type,
                       const double  strain,
                       const double *lateral)
      {
        dealii::Tensor<2, 3> deformation(dealii::unit_symmetric_tensor<3>());
        if (type == Type::simple_shear)
          deformation[0][1] = strain;
        else
          deformation[0][0] = std::exp(strain);
        if (type == Type::uniaxial_stress)
          {
            deformation[1][1] = std::exp(lateral[0]);
            deformation[2][2] = std::exp(lateral[1]);
          }
        return deformation;
      }
    } // namespace



    MaterialPointDriver::MaterialPointDriver(const MaterialParameters &material,
                                             const LoadingPathParameters &path)
      : material(with_heating(material, path.adiabatic))
      , path(path)
      , model(create_material_model(this->material))
    {
    }



    std::vector<MaterialPointRecord>
    MaterialPointDriver::run() const
    {
      const double duration  = std::abs(path.final_strain) / path.strain_rate;
      const double time_step = duration / path.n_steps;
      const ThermoelasticProperties elasticity(material);
      const double                  tolerance = 1e-12 * material.youngs_modulus;

      MaterialPointState   state = model->initial_state();
      dealii::Tensor<2, 3> old_deformation(dealii::unit_symmetric_tensor<3>());
      double               lateral[2]   = {0, 0};
      double               plastic_work = 0;

      std::vector<MaterialPointRecord> records;
      records.reserve(path.n_steps + 1);
      const auto record = [&](const double time, const double strain) {
        const dealii::Tensor<2, 3> rotation = spin(path.rotation_rate * time);
        const dealii::SymmetricTensor<2, 3> sigma = dealii::symmetrize(
          dealii::transpose(rotation) *
          dealii::Tensor<2, 3>(cauchy_stress(state, old_deformation)) *
          rotation);
        records.push_back(
          {time,
           strain,
           path.type == Type::simple_shear ? sigma[0][1] : sigma[0][0],
           state.equivalent_plastic_strain,
           state.temperature,
           plastic_work,
           dealii::determinant(old_deformation),
           sigma});
      };
      record(0, 0);

      for (unsigned int step = 1; step <= path.n_steps; ++step)
        {
          const double time   = step * time_step;
          const double strain = path.final_strain * step / path.n_steps;
          const dealii::Tensor<2, 3> rotation = spin(path.rotation_rate * time);

          // Lateral stiffness d tau_22 / d ln(lambda_2) etc. of the elastic
          // material, for the fixed-point iteration of uniaxial stress.
          const double bulk     = elasticity.bulk_modulus(state.temperature);
          const double shear    = elasticity.shear_modulus(state.temperature);
          const double diagonal = bulk + 4. / 3. * shear,
                       coupling = bulk - 2. / 3. * shear;

          MaterialPointState   new_state;
          dealii::Tensor<2, 3> new_deformation, stress;
          double               work = 0;
          for (unsigned int iteration = 0;; ++iteration)
            {
              AssertThrow(iteration < 200,
                          dealii::ExcMessage(
                            "The uniaxial stress condition could not be met "
                            "at strain " +
                            std::to_string(strain) + "."));
              new_state = state;
              new_deformation =
                rotation * path_deformation(path.type, strain, lateral);
              model->update(time_step,
                            {&old_deformation, 1},
                            {&new_deformation, 1},
                            {&new_state, 1},
                            {&stress, 1},
                            {&work, 1});
              if (path.type != Type::uniaxial_stress)
                break;
              const dealii::Tensor<2, 3> tau =
                dealii::transpose(rotation) *
                dealii::Tensor<2, 3>(new_state.kirchhoff_stress) * rotation;
              if (std::abs(tau[1][1]) <= tolerance &&
                  std::abs(tau[2][2]) <= tolerance)
                break;
              const double determinant =
                diagonal * diagonal - coupling * coupling;
              lateral[0] -=
                (diagonal * tau[1][1] - coupling * tau[2][2]) / determinant;
              lateral[1] -=
                (diagonal * tau[2][2] - coupling * tau[1][1]) / determinant;
            }
          state           = new_state;
          old_deformation = new_deformation;
          plastic_work += work;
          record(time, strain);
        }
      return records;
    }



    void
    write_material_point_csv(const std::vector<MaterialPointRecord> &records,
                             const std::string                      &filename)
    {
      const std::string temporary = filename + ".tmp";
      {
        std::ofstream out(temporary);
        require_input(static_cast<bool>(out),
                      "Output file = " + filename + " cannot be written");
        out << "time,strain,stress,equivalent_plastic_strain,temperature\n";
        out.precision(10);
        for (const MaterialPointRecord &row : records)
          out << row.time << ',' << row.strain << ',' << row.stress << ','
              << row.equivalent_plastic_strain << ',' << row.temperature
              << '\n';
        out.close();
        if (!out)
          {
            std::remove(temporary.c_str());
            throw InputError("Output file = " + filename +
                             " could not be written completely");
          }
      }
      std::error_code error;
      std::filesystem::rename(temporary, filename, error);
      if (error)
        {
          std::remove(temporary.c_str());
          throw InputError("Output file = " + filename +
                           " cannot be written: " + error.message());
        }
    }
  } // namespace Material
} // namespace meshfrac
