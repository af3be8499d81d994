#ifndef meshfrac_efg_box_around_h
#define meshfrac_efg_box_around_h

#include <cmath>
#include <deal.II/base/bounding_box.h>
#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>

namespace meshfrac
{
  namespace EFG
  {
    /// The axis-parallel box of half-width @p radius around @p x.
    template <int dim>
    inline dealii::BoundingBox<dim>
    box_around(const dealii::Point<dim> &x, const double radius)
    {
      dealii::Point<dim> lower = x, upper = x;
      for (unsigned int d = 0; d < dim; ++d)
        {
          lower[d] -= radius;
          upper[d] += radius;
        }
      return dealii::BoundingBox<dim>(std::make_pair(lower, upper));
    }

    /**
     * The axis-parallel box around the ellipsoid |T (y - x)| < @p radius of
     * stretch @p T (ParticleSet): its half-width in direction d is
     * radius sqrt((T^-2)_dd). For T = identity it is box_around(x, radius).
     */
    template <int dim>
    inline dealii::BoundingBox<dim>
    box_around(const dealii::Point<dim>              &x,
               const double                           radius,
               const dealii::SymmetricTensor<2, dim> &T)
    {
      const dealii::SymmetricTensor<2, dim> T_inverse = dealii::invert(T);
      dealii::Point<dim>                    lower = x, upper = x;
      for (unsigned int d = 0; d < dim; ++d)
        {
          double square = 0;
          for (unsigned int j = 0; j < dim; ++j)
            square += T_inverse[d][j] * T_inverse[d][j];
          lower[d] -= radius * std::sqrt(square);
          upper[d] += radius * std::sqrt(square);
        }
      return dealii::BoundingBox<dim>(std::make_pair(lower, upper));
    }
  } // namespace EFG
} // namespace meshfrac

#endif
