#include <cmath>
#include <deal.II/base/exceptions.h>
#include <meshfrac/shell/fibre_material.h>
#include <string>

namespace meshfrac
{
  namespace Shell
  {
    using namespace dealii;

    namespace
    {
      /// The stretch [[sqrt(I + 2 E_p), 0], [0, @p thickness_stretch]] of
      /// the in-plane block E_p of @p strain.
      Tensor<2, 3>
      plane_stretch(const SymmetricTensor<2, 3> &strain,
                    const double                 thickness_stretch)
      {
        // sqrt(C) = (C + sqrt(det C) I) / sqrt(tr C + 2 sqrt(det C)) for a
        // symmetric positive definite 2 x 2 matrix C.
        const double c11 = 1 + 2 * strain[0][0], c22 = 1 + 2 * strain[1][1],
                     c12      = 2 * strain[0][1];
        const double root_det = std::sqrt(c11 * c22 - c12 * c12);
        const double scale    = 1 / std::sqrt(c11 + c22 + 2 * root_det);
        Tensor<2, 3> U;
        U[0][0] = (c11 + root_det) * scale;
        U[1][1] = (c22 + root_det) * scale;
        U[0][1] = U[1][0] = c12 * scale;
        U[2][2]           = thickness_stretch;
        return U;
      }
    } // namespace



    FibreMaterial::FibreMaterial(const Material::MaterialParameters &parameters,
                                 const double shear_correction)
      : model(Material::create_material_model(parameters))
      , elasticity(parameters)
      , shear_correction(shear_correction)
      , tolerance(1e-10 * parameters.youngs_modulus)
    {
    }



    FibrePointState
    FibreMaterial::initial_state() const
    {
      FibrePointState state;
      state.material = model->initial_state();
      return state;
    }



    double
    FibreMaterial::stored_energy_density(const FibrePointState &state) const
    {
      const double shear_stiffness =
        shear_correction *
        elasticity.shear_modulus(state.material.temperature);
      return model->stored_energy_density(state.material) +
             (state.transverse_shear[0] * state.transverse_shear[0] +
              state.transverse_shear[1] * state.transverse_shear[1]) /
               (2 * shear_stiffness);
    }



    SymmetricTensor<2, 3>
    FibreMaterial::update(const double                 time_step,
                          const SymmetricTensor<2, 3> &strain,
                          FibrePointState             &state,
                          double                      &plastic_work) const
    {
      const Tensor<2, 3> old_stretch(state.stretch);
      const double       temperature = state.material.temperature;
      const double       bulk        = elasticity.bulk_modulus(temperature),
                   shear             = elasticity.shear_modulus(temperature);
      // d tau_33 / d ln(lambda) of an elastic step.
      const double slope = bulk + 4. / 3. * shear;

      // The elastic predictor of y = ln(lambda): tau_33 + lambda_L tr(d eps)
      // + 2 G d eps_33 = 0 with the mid-step strain increment of the
      // Hughes-Winget update, tr(dU_p U_mid^-1) in the plane and
      // 2 tanh(dy / 2) along the fibre (exact for an elastic step, so that
      // an elastic point needs one model update).
      const Tensor<2, 3> plane     = plane_stretch(strain, 1);
      Tensor<2, 3>       old_plane = old_stretch;
      old_plane[2][2]              = 1;
      const double in_plane_increment =
        trace((plane - old_plane) * invert(0.5 * (plane + old_plane)));
      const double fibre_increment =
        -(state.material.kirchhoff_stress[2][2] +
          (bulk - 2. / 3. * shear) * in_plane_increment) /
        slope;
      // Secant iterations on y for tau_33(y) = 0.
      double y =
        std::log(state.stretch[2][2]) + 2 * std::atanh(0.5 * fibre_increment);
      double                       y_old = 0, residual_old = 0;
      Material::MaterialPointState material;
      Tensor<2, 3>                 stretch, first_piola;
      double                       work = 0;
      for (unsigned int iteration = 0;; ++iteration)
        {
          AssertThrow(iteration < 50,
                      ExcMessage("The plane stress condition of a shell "
                                 "integration point was not met (tau_33 = " +
                                 std::to_string(residual_old) + " Pa)."));
          material = state.material;
          stretch  = plane_stretch(strain, std::exp(y));
          model->update(time_step,
                        {&old_stretch, 1},
                        {&stretch, 1},
                        {&material, 1},
                        {&first_piola, 1},
                        {&work, 1});
          const double residual = material.kirchhoff_stress[2][2];
          if (std::abs(residual) <= tolerance)
            break;
          const double secant = iteration == 0 || residual == residual_old ?
                                  slope :
                                  (residual - residual_old) / (y - y_old);
          y_old               = y;
          residual_old        = residual;
          y -= residual / secant;
        }

      state.material = material;
      state.stretch  = symmetrize(stretch);
      plastic_work += work;
      const double G            = material.temperature == temperature ?
                                    shear :
                                    elasticity.shear_modulus(material.temperature);
      state.transverse_shear[0] = 2 * shear_correction * G * strain[0][2];
      state.transverse_shear[1] = 2 * shear_correction * G * strain[1][2];

      const Tensor<2, 3>    inverse = invert(stretch);
      SymmetricTensor<2, 3> S =
        symmetrize(inverse * Tensor<2, 3>(material.kirchhoff_stress) * inverse);
      S[2][2] = 0;
      S[0][2] = state.transverse_shear[0];
      S[1][2] = state.transverse_shear[1];
      return S;
    }



    SymmetricTensor<2, 3>
    FibreMaterial::cauchy_stress(const FibrePointState &state)
    {
      const Tensor<2, 3> U(state.stretch);
      Tensor<2, 3>       shear;
      shear[0][2] = shear[2][0] = state.transverse_shear[0];
      shear[1][2] = shear[2][1] = state.transverse_shear[1];
      SymmetricTensor<2, 3> sigma =
        (state.material.kirchhoff_stress + symmetrize(U * shear * U)) /
        determinant(U);
      sigma[2][2] = 0;
      return sigma;
    }
  } // namespace Shell
} // namespace meshfrac
