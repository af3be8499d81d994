#ifndef meshfrac_efg_box_around_h
#define meshfrac_efg_box_around_h

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/point.h>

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
  } // namespace EFG
} // namespace meshfrac

#endif
