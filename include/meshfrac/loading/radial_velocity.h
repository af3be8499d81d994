#ifndef meshfrac_loading_radial_velocity_h
#define meshfrac_loading_radial_velocity_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <cmath>

namespace meshfrac
{
  namespace Loading
  {
    /**
     * Loading/Initial radial velocity: the velocity @p v0 directed away from
     * the tube's axis (the x axis) at @p x, the same at every radius, for the
     * EFG particles and the shell's mid-surface vertices alike.
     */
    inline dealii::Tensor<1, 3>
    radial_velocity(const double v0, const dealii::Point<3> &x)
    {
      const double r = std::hypot(x[1], x[2]);
      return dealii::Tensor<1, 3>({0., v0 * x[1] / r, v0 * x[2] / r});
    }
  } // namespace Loading
} // namespace meshfrac

#endif
