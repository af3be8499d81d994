#ifndef meshfrac_shell_fibre_material_h
#define meshfrac_shell_fibre_material_h

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <memory>
#include <meshfrac/material/material_model.h>
#include <meshfrac/material/material_parameters.h>
#include <meshfrac/material/thermoelastic_properties.h>

namespace meshfrac
{
  namespace Shell
  {
    /**
     * What a through-thickness integration point of the shell remembers:
     * the state of the bulk material model, the stretch it saw last and
     * the (elastic) transverse shear stress.
     */
    struct FibrePointState
    {
      /// The state of the bulk material model.
      Material::MaterialPointState material;
      /// The stretch U of the last update in the local frame: the
      /// in-plane block and the thickness stretch U_33 of plane stress.
      dealii::SymmetricTensor<2, 3> stretch =
        dealii::unit_symmetric_tensor<3>();
      /// The second Piola-Kirchhoff transverse shear stresses S_13, S_23.
      dealii::Tensor<1, 2> transverse_shear;
    };



    /**
     * The bulk MaterialModel of the EFG solver (elastic, rate-independent
     * J2 or Zhou viscoplastic, create_material_model()) in plane stress at
     * an integration point of the shell, in the local frame
     * (ShellElement::local_frame(), e_3 along the fibre) of the reference
     * configuration.
     *
     * From the Green-Lagrange strain E of the shell kinematics in that
     * frame:
     *
     *  - the material sees the stretch U = [[U_p, 0], [0, lambda]], U_p =
     *    sqrt(I + 2 E_p) of the in-plane block E_p (so U is the right
     *    stretch of the in-plane deformation: a rigid rotation of the shell
     *    does not reach the material at all), with the thickness stretch
     *    lambda chosen such that tau_33 = 0 (plane stress along the fibre).
     *    lambda is found by secant iterations on ln lambda to |tau_33| <=
     *    1e-10 E0, started from the elastic predictor (exact for an elastic
     *    step of the hypoelastic models: one model update) and continued
     *    first with the elastic slope K + 4 G / 3 of tau_33 (plastic points:
     *    a few updates);
     *  - since U has no transverse shear part, the material's stress has
     *    none; the transverse shear is linear elastic, S_a3 = 2 k G(T) E_a3
     *    with the shear correction factor k and the shear modulus at the
     *    point's temperature (the MITC4 assumed strains of E_a3);
     *  - the second Piola-Kirchhoff stress is S = U^{-1} tau U^{-1} plus
     *    the transverse shear, S_33 = 0. Its work S : dE per unit reference
     *    volume is that of the material (tau : D dt).
     */
    class FibreMaterial
    {
    public:
      /// The model of @p parameters, transverse shear factor
      /// @p shear_correction.
      FibreMaterial(const Material::MaterialParameters &parameters,
                    double                              shear_correction);

      /// The state of an undeformed, unstressed point.
      FibrePointState
      initial_state() const;

      /**
       * The elastic energy that @p state stores per unit reference volume
       * [J/m^3]: the bulk model's (Material::MaterialModel::
       * stored_energy_density()) plus the transverse shear's,
       * (S_13^2 + S_23^2) / (2 k G) with the shear correction k.
       */
      double
      stored_energy_density(const FibrePointState &state) const;

      /**
       * Advance @p state by @p time_step to the Green-Lagrange strain
       * @p strain (local frame; E_33 is not used) and return the second
       * Piola-Kirchhoff stress S in the local frame; adds the plastic work
       * of the step per unit reference volume [J/m^3] to @p plastic_work.
       */
      dealii::SymmetricTensor<2, 3>
      update(double                               time_step,
             const dealii::SymmetricTensor<2, 3> &strain,
             FibrePointState                     &state,
             double                              &plastic_work) const;

      /**
       * The Cauchy stress of @p state in the local frame rotated with the
       * point (U S U / det U, with sigma_33 = 0): its invariants are those
       * of the Cauchy stress.
       */
      static dealii::SymmetricTensor<2, 3>
      cauchy_stress(const FibrePointState &state);

      /// Mass density in the reference configuration [kg/m^3].
      double
      density() const
      {
        return model->density();
      }

    private:
      const std::unique_ptr<Material::MaterialModel> model;
      const Material::ThermoelasticProperties        elasticity;
      const double                                   shear_correction;
      /// The tolerance of |tau_33| [Pa].
      const double tolerance;
    };
  } // namespace Shell
} // namespace meshfrac

#endif
