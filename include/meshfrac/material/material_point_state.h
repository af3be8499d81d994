#ifndef meshfrac_material_material_point_state_h
#define meshfrac_material_material_point_state_h

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

namespace meshfrac
{
  namespace Material
  {
    /**
     * What a material point remembers between steps: everything the stress
     * update of the hypoelastic models needs, and nothing else, so that the
     * state can travel with the point (parallel transfer, checkpoints) as 8
     * plain doubles.
     */
    struct MaterialPointState
    {
      /// Kirchhoff stress tau = J sigma in the current configuration [Pa].
      dealii::SymmetricTensor<2, 3> kirchhoff_stress;
      /// Equivalent plastic strain epsbar = int sqrt(2/3 D_vp : D_vp) dt.
      double equivalent_plastic_strain = 0;
      /// Absolute temperature [K].
      double temperature = 0;

      /// Write or read the state with a boost or deal.II archive.
      template <class Archive>
      void
      serialize(Archive &archive, const unsigned int /*version*/)
      {
        archive &kirchhoff_stress &equivalent_plastic_strain &temperature;
      }
    };



    /**
     * The Cauchy stress sigma = tau / J of @p state at the deformation
     * gradient @p deformation_gradient.
     */
    inline dealii::SymmetricTensor<2, 3>
    cauchy_stress(const MaterialPointState   &state,
                  const dealii::Tensor<2, 3> &deformation_gradient)
    {
      return state.kirchhoff_stress / dealii::determinant(deformation_gradient);
    }



    /**
     * The von Mises equivalent stress sqrt(3/2 s : s) of @p stress, s its
     * deviator. @p Number is double, or Lanes for several points at once;
     * s : s is summed in the order of SymmetricTensor::norm().
     */
    template <typename Number>
    inline Number
    von_mises_stress(const dealii::SymmetricTensor<2, 3, Number> &stress)
    {
      using std::sqrt;
      const dealii::SymmetricTensor<2, 3, Number> s = dealii::deviator(stress);
      const auto square = [&s](const unsigned int i) {
        const Number entry = s.access_raw_entry(i);
        return entry * entry;
      };
      return std::sqrt(1.5) *
             sqrt(square(0) + square(1) + square(2) + 2. * square(3) +
                  2. * square(4) + 2. * square(5));
    }
  } // namespace Material
} // namespace meshfrac

#endif
