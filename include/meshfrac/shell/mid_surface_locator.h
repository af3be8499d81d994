#ifndef meshfrac_shell_mid_surface_locator_h
#define meshfrac_shell_mid_surface_locator_h

#include <deal.II/base/point.h>
#include <meshfrac/shell/shell_model.h>
#include <utility>

namespace meshfrac
{
  namespace Shell
  {
    /**
     * The cell of @p model's mid-surface whose element is closest to
     * @p point and the natural coordinates (r, s) in [-1, 1]^2 of the
     * closest point on it (Gauss-Newton on the bilinear surface, kept in
     * the cell). Looks at all active cells (also those of other ranks of a
     * parallel::shared::Triangulation). Throws if @p point is not within a
     * cell diameter of the mid-surface.
     */
    std::pair<ShellModel::CellIterator, dealii::Point<2>>
    locate_on_mid_surface(const ShellModel       &model,
                          const dealii::Point<3> &point);
  } // namespace Shell
} // namespace meshfrac

#endif
