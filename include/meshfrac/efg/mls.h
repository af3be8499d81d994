#ifndef meshfrac_efg_mls_h
#define meshfrac_efg_mls_h

#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

namespace meshfrac
{
  namespace EFG
  {
    /**
     * Quartic spline weight w(s) = 1 - 6 s^2 + 8 s^3 - 3 s^4 for s < 1, zero
     * otherwise (doc/theory.md section 2.2). C^2 at s = 0 and C^1 at s = 1.
     */
    inline double
    quartic_spline(const double s)
    {
      return s < 1 ? 1 + s * s * (-6 + s * (8 - 3 * s)) : 0.;
    }

    /**
     * w'(s) / s = -12 (1 - s)^2 for s < 1: the gradient of w(|x - X| / r)
     * is this times (x - X) / r^2, without a division by |x - X|.
     */
    inline double
    quartic_spline_derivative_over_s(const double s)
    {
      return s < 1 ? -12 * (1 - s) * (1 - s) : 0.;
    }

    /**
     * How the shape functions of an evaluation point were obtained.
     */
    enum class MLSStatus : unsigned char
    {
      /// Linear MLS on the regular supports.
      regular,
      /// Linear MLS on supports enlarged by the fallback factor.
      enlarged,
      /// Shepard functions (constant basis) on the enlarged supports.
      shepard,
      /// No particle sees the point: it is dropped (empty support).
      removed
    };

    /**
     * Linear-basis MLS shape functions and their gradients at one point
     * @p x from the @p n particles at @p positions[index[k]] with support
     * radii @p radius_scale x @p radii[index[k]] and stretches
     * @p stretches[index[k]] (ParticleSet: the weight is
     * w(|T (x - X)| / r)), all of which must be within their supports. The
     * basis p = [1, (X - x)/rho] is shifted to x and scaled by the largest
     * radius rho, so that the moment matrix A is O(1) and its reciprocal
     * condition number is scale-free; the shift is frozen for the
     * differentiation, which is exact because the MLS functions do not depend
     * on the shift. No particle volume enters the weights.
     *
     * Returns false (and leaves @p values and @p gradients undefined) if
     * n < dim + 1, A is not positive definite, or the 1-norm estimate of its
     * reciprocal condition number, returned in @p rcond, is below
     * @p threshold. Never produces NaN when it returns true.
     */
    template <int dim>
    bool
    compute_mls(const dealii::Point<dim>              &x,
                unsigned int                           n,
                const unsigned int                    *index,
                const dealii::Point<dim>              *positions,
                const double                          *radii,
                const dealii::SymmetricTensor<2, dim> *stretches,
                double                                 radius_scale,
                double                                 threshold,
                double                                *values,
                dealii::Tensor<1, dim>                *gradients,
                double                                &rcond);

    /**
     * Shepard functions N_I = w_I / sum_J w_J and their gradients (the
     * fallback: partition of unity only). Requires n >= 1; with all
     * particles strictly inside their supports sum_J w_J > 0.
     */
    template <int dim>
    void
    compute_shepard(const dealii::Point<dim>              &x,
                    unsigned int                           n,
                    const unsigned int                    *index,
                    const dealii::Point<dim>              *positions,
                    const double                          *radii,
                    const dealii::SymmetricTensor<2, dim> *stretches,
                    double                                 radius_scale,
                    double                                *values,
                    dealii::Tensor<1, dim>                *gradients);
  } // namespace EFG
} // namespace meshfrac

#endif
