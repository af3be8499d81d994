#ifndef meshfrac_material_hypoelastic_model_h
#define meshfrac_material_hypoelastic_model_h

#include <meshfrac/material/material_model.h>
#include <meshfrac/material/thermoelastic_properties.h>

namespace meshfrac
{
  namespace Material
  {
    /**
     * The flow rule of the elastic model: no plastic flow.
     */
    struct NoPlasticFlow
    {
      /// Take (nothing) from @p parameters.
      explicit NoPlasticFlow(const MaterialParameters &parameters);

      /// The flow rule of a step of any length: this one.
      const NoPlasticFlow &
      step(double /*time_step*/) const
      {
        return *this;
      }

      /// Zero.
      double
      plastic_strain_increment(double trial_stress,
                               double three_shear_modulus,
                               double equivalent_plastic_strain,
                               double temperature) const;
    };



    /**
     * Isotropic thermo-hypoelasticity in the Jaumann rate of the Kirchhoff
     * stress with von Mises (J2) plastic flow (doc/theory.md section 3.1):
     *
     *     tau_dot - W tau + tau W = C(T) : (D - D_vp - alpha(T) T_dot I),
     *     D_vp = (3/2) (epsbar_dot / sigmabar) s,
     *     rho0 c_p T_dot = beta tau : D_vp = beta sigmabar epsbar_dot.
     *
     * One step per point:
     * 1. hughes_winget_increment() gives the strain increment and the
     *    incremental rotation R; the old stress is rotated, R tau_n R^T (this
     *    is the objective integration of the Jaumann rate).
     * 2. The elastic trial stress adds C(T_n) : Delta eps; the flow rule
     *    (template argument @p Flow: NoPlasticFlow, RateIndependentFlow or
     *    PowerLawFlow; Flow::step(dt) is the rule of one step, with the
     *    constants that depend on dt computed once per call) returns Delta
     *    epsbar for the trial equivalent stress,
     *    and the deviator is scaled back radially, sigmabar_{n+1} =
     *    sigmabar_tr - 3 G Delta epsbar.
     * 3. The plastic work sigmabar_{n+1} Delta epsbar (per unit reference
     *    volume, as tau is the Kirchhoff stress) heats the point by beta /
     *    (rho0 c_p) times itself, and the thermal strain alpha Delta T
     *    lowers the pressure by 3 K alpha Delta T (the thermal strain is
     *    volumetric, so it does not change the deviatoric return).
     *
     * The moduli and g use the temperature at the start of the step (the
     * temperature changes by far less than a kelvin per explicit step).
     * With beta = 0 the model is isothermal.
     */
    template <typename Flow>
    class HypoelasticModel : public MaterialModel
    {
    public:
      /// Take the constants from @p parameters.
      explicit HypoelasticModel(const MaterialParameters &parameters);

      void
      update(
        double                                               time_step,
        const dealii::ArrayView<const dealii::Tensor<2, 3>> &old_deformation,
        const dealii::ArrayView<const dealii::Tensor<2, 3>> &new_deformation,
        const dealii::ArrayView<MaterialPointState>         &states,
        const dealii::ArrayView<dealii::Tensor<2, 3>>
                                        &first_piola_kirchhoff_stress,
        const dealii::ArrayView<double> &plastic_work_increment) const override;

      double
      stored_energy_density(const MaterialPointState &state) const override;

      MaterialPointState
      initial_state() const override;

      double
      dilatational_wave_speed(double temperature) const override;

      double
      max_dilatational_wave_speed(
        const dealii::ArrayView<const MaterialPointState> &states)
        const override;

      double
      density() const override;

    private:
      const ThermoelasticProperties elasticity;
      const Flow                    flow;
      /// beta / (rho0 c_p) [K m^3 / J].
      const double heating_per_plastic_work;
      const double initial_temperature;
    };
  } // namespace Material
} // namespace meshfrac

#endif
