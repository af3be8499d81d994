#ifndef meshfrac_material_material_model_h
#define meshfrac_material_material_model_h

#include <deal.II/base/array_view.h>
#include <deal.II/base/tensor.h>
#include <memory>
#include <meshfrac/material/material_parameters.h>
#include <meshfrac/material/material_point_state.h>

namespace meshfrac
{
  namespace Material
  {
    /**
     * The bulk constitutive model as the explicit solver sees it: one
     * virtual call updates a whole batch of material points (e.g. all
     * quadrature points of a set of cells) from the deformation gradients
     * at the start and at the end of a step.
     *
     * A typical use in the time loop:
     * @code
     *   model->update(dt, F_old, F_new, states, P, plastic_work);
     *   // f_int += Grad N^T P JxW;  W_p += plastic_work . JxW
     * @endcode
     * with all arrays of the same length, one entry per point. The states
     * are initialised with initial_state().
     */
    class MaterialModel
    {
    public:
      /// Destructor.
      virtual ~MaterialModel() = default;

      /**
       * Advance the points by the time step @p time_step from the deformation
       * gradients @p old_deformation (F_n) to @p new_deformation (F_{n+1}),
       * updating @p states in place, and write the first Piola-Kirchhoff
       * stress P = tau F_{n+1}^{-T} of each point into
       * @p first_piola_kirchhoff_stress and the plastic work of the step per
       * unit reference volume [J/m^3] into @p plastic_work_increment.
       */
      virtual void
      update(
        double                                               time_step,
        const dealii::ArrayView<const dealii::Tensor<2, 3>> &old_deformation,
        const dealii::ArrayView<const dealii::Tensor<2, 3>> &new_deformation,
        const dealii::ArrayView<MaterialPointState>         &states,
        const dealii::ArrayView<dealii::Tensor<2, 3>>
                                        &first_piola_kirchhoff_stress,
        const dealii::ArrayView<double> &plastic_work_increment) const = 0;

      /**
       * The elastic energy that @p state stores per unit reference volume
       * [J/m^3], from its stress alone: the complementary energy
       * tau : C(T)^-1 : tau / 2 = s : s / (4 G) + p^2 / (2 K) of the
       * Kirchhoff stress tau (deviator s, mean p) with the moduli at the
       * point's temperature. Not the work of the stress: the independent
       * energy account (doc/theory.md section 1.6) compares it, with the
       * plastic work, against the work of the forces.
       */
      virtual double
      stored_energy_density(const MaterialPointState &state) const = 0;

      /// The state of an undeformed, unstressed point.
      virtual MaterialPointState
      initial_state() const = 0;

      /**
       * The dilatational wave speed c_d [m/s] at @p temperature, in the
       * reference configuration (for the stable time step h / c_d).
       */
      virtual double
      dilatational_wave_speed(double temperature) const = 0;

      /// The largest dilatational wave speed over the points @p states.
      virtual double
      max_dilatational_wave_speed(
        const dealii::ArrayView<const MaterialPointState> &states) const = 0;

      /// Mass density in the reference configuration [kg/m^3].
      virtual double
      density() const = 0;
    };



    /**
     * The model named by MaterialParameters::model, with the constants of
     * @p parameters: "elastic", "rate-independent J2" or "Zhou
     * viscoplastic".
     */
    std::unique_ptr<MaterialModel>
    create_material_model(const MaterialParameters &parameters);
  } // namespace Material
} // namespace meshfrac

#endif
