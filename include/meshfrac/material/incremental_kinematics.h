#ifndef meshfrac_material_incremental_kinematics_h
#define meshfrac_material_incremental_kinematics_h

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

namespace meshfrac
{
  namespace Material
  {
    /**
     * The kinematics of one step from F_n to F_{n+1} for an objective
     * integration of a Jaumann-rate law: the strain increment D dt and the
     * incremental rotation that carries the old stress to the new
     * configuration. @p Number is double, or Lanes for several points at
     * once.
     */
    template <typename Number = double>
    struct IncrementalKinematics
    {
      /// Delta eps = sym(Delta L), the rate of deformation times dt.
      dealii::SymmetricTensor<2, 3, Number> strain_increment;
      /// The incremental rotation R (orthogonal to round-off).
      dealii::Tensor<2, 3, Number> rotation;
    };



    /**
     * The algorithm of Hughes and Winget (IJNME 15, 1980): the velocity
     * gradient times dt at the mid-step configuration,
     *
     *     Delta L = (F_{n+1} - F_n) F_{n+1/2}^{-1},   F_{n+1/2} = (F_n +
     * F_{n+1})/2,
     *
     * with skew part Delta W, and the Cayley transforms
     *
     *     R = (I - Delta W / 2)^{-1} (I + Delta W / 2),
     *     R_half = (I - Delta W / 4)^{-1} (I + Delta W / 4)
     *
     * of the step and of its second half. The strain increment is the
     * mid-step rate of deformation sym(Delta L) carried to the end of the
     * step, R_half sym(Delta L) R_half^T; the old stress is carried by R.
     * The stress update tau_{n+1} = R tau_n R^T + C : Delta eps (- plastic
     * and thermal parts) is then a second-order accurate integration of the
     * Jaumann rate (carrying the increment by R_half instead of leaving it
     * unrotated removes the first-order error W Delta tau dt / 2 of the
     * original scheme; for isotropic C it is the same as rotating the stress
     * increment). It is incrementally objective: for a rigid increment
     * F_{n+1} = Q F_n, sym(Delta L) = 0 and R = Q exactly (to round-off), so
     * a rigid rotation of any size leaves the stress invariants unchanged.
     *
     * Always inlined: in a function compiled for a wider instruction set
     * (MESHFRAC_KERNEL_CLONES) it is compiled for that set, too.
     */
    template <typename Number>
    inline DEAL_II_ALWAYS_INLINE IncrementalKinematics<Number>
                                 hughes_winget_increment(
      const dealii::Tensor<2, 3, Number> &old_deformation,
      const dealii::Tensor<2, 3, Number> &new_deformation)
    {
      using Tensor = dealii::Tensor<2, 3, Number>;
      const Tensor increment =
        (new_deformation - old_deformation) *
        dealii::invert(0.5 * (old_deformation + new_deformation));
      // The Cayley transform of a skew A with axial vector a has the
      // closed form (I - A)^{-1} (I + A) = I + 2 / (1 + |a|^2) (A + A^2).
      const Tensor quarter_spin =
        0.125 * (increment - dealii::transpose(increment));
      const Tensor identity(dealii::unit_symmetric_tensor<3, Number>());
      const Tensor square = quarter_spin * quarter_spin;
      // |a|^2 = -tr(A^2) / 2 for A = quarter_spin.
      const Number a2 = -0.5 * dealii::trace(square);
      const Tensor half_rotation =
        identity + (2 / (1 + a2)) * (quarter_spin + square);
      return {dealii::symmetrize(half_rotation *
                                 Tensor(dealii::symmetrize(increment)) *
                                 dealii::transpose(half_rotation)),
              identity + (2 / (1 + 4 * a2)) * (2 * quarter_spin + 4 * square)};
    }
  } // namespace Material
} // namespace meshfrac

#endif
