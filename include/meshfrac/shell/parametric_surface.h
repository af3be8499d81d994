#ifndef meshfrac_shell_parametric_surface_h
#define meshfrac_shell_parametric_surface_h

#include <deal.II/base/point.h>
#include <deal.II/grid/tria.h>
#include <functional>

namespace meshfrac
{
  namespace Shell
  {
    /**
     * Make @p triangulation (empty) a structured @p n_1 x @p n_2 quad mesh
     * of the parametric surface x(xi, eta), (xi, eta) in [0, 1]^2, with
     * vertices at the images of the uniform grid: the obstacle-course
     * shells (plates, cylinder segments, spherical caps) in one call. All
     * cells are consistently oriented (their normals are those of
     * dx/dxi x dx/deta); material id 0, boundary id 0.
     */
    void
    create_parametric_surface(
      dealii::Triangulation<2, 3>                           &triangulation,
      unsigned int                                           n_1,
      unsigned int                                           n_2,
      const std::function<dealii::Point<3>(double, double)> &surface);
  } // namespace Shell
} // namespace meshfrac

#endif
