#ifndef meshfrac_material_material_point_driver_h
#define meshfrac_material_material_point_driver_h

#include <deal.II/base/symmetric_tensor.h>
#include <memory>
#include <meshfrac/material/loading_path_parameters.h>
#include <meshfrac/material/material_model.h>
#include <meshfrac/material/material_parameters.h>
#include <string>
#include <vector>

namespace meshfrac
{
  namespace Material
  {
    /**
     * One row of a material point history.
     */
    struct MaterialPointRecord
    {
      /// Time [s].
      double time;
      /// True axial strain ln(lambda_1), or the shear gamma.
      double strain;
      /// Cauchy sigma_11, or sigma_12 (in the co-rotating frame) [Pa].
      double stress;
      /// Equivalent plastic strain epsbar.
      double equivalent_plastic_strain;
      /// Temperature [K].
      double temperature;
      /// Accumulated plastic work per unit reference volume [J/m^3].
      double plastic_work;
      /// J = det F (the Kirchhoff stress is J times the Cauchy stress).
      double volume_ratio;
      /// The whole Cauchy stress in the co-rotating frame [Pa].
      dealii::SymmetricTensor<2, 3> cauchy_stress;
    };



    /**
     * Drives one material point through a LoadingPathParameters path with
     * the batch interface of MaterialModel (a batch of one point), as the
     * explicit solver would. With a superposed spin of rate omega about e3
     * the deformation gradient is F(t) = Q(omega t) F_0(t), F_0 the path
     * without spin; the results are reported in the co-rotating frame,
     * Q^T sigma Q, so that an objective model gives the same history for any
     * spin.
     *
     * For uniaxial stress the two lateral stretches of F_0 are found in each
     * step such that the lateral co-rotated stresses vanish (to 1e-12 E0),
     * by a fixed-point iteration with the elastic lateral stiffness, which
     * converges because the elastic-plastic tangent is softer than the
     * elastic one.
     */
    class MaterialPointDriver
    {
    public:
      /**
       * Set up the model of @p material (isothermal: with a Taylor-Quinney
       * coefficient of zero, unless @p path asks for adiabatic heating).
       */
      MaterialPointDriver(const MaterialParameters    &material,
                          const LoadingPathParameters &path);

      /// The history: the initial state and one record per step.
      std::vector<MaterialPointRecord>
      run() const;

    private:
      const MaterialParameters             material;
      const LoadingPathParameters          path;
      const std::unique_ptr<MaterialModel> model;
    };



    /**
     * Write @p records as CSV with the columns
     * time,strain,stress,equivalent_plastic_strain,temperature to
     * @p filename: first into a temporary file next to it, renamed only once
     * it is complete, so that no half-written file is left as a result.
     * Throws InputError (naming the entry "Output file") if the file cannot
     * be written.
     */
    void
    write_material_point_csv(const std::vector<MaterialPointRecord> &records,
                             const std::string                      &filename);
  } // namespace Material
} // namespace meshfrac

#endif
