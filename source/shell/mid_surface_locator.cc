#include <algorithm>
#include <deal.II/base/bounding_box.h>
#include <limits>
#include <meshfrac/shell/mid_surface_locator.h>
#include <sstream>
#include <stdexcept>

namespace meshfrac
{
  namespace Shell
  {
    using namespace dealii;

    std::pair<ShellModel::CellIterator, Point<2>>
    locate_on_mid_surface(const ShellModel &model, const Point<3> &point)
    {
      std::pair<ShellModel::CellIterator, Point<2>> best;
      double distance = std::numeric_limits<double>::max();
      for (const auto &cell : model.get_triangulation().active_cell_iterators())
        {
          BoundingBox<3> box = cell->bounding_box();
          box.extend(cell->diameter());
          if (!box.point_inside(point))
            continue;
          const ShellElement element = model.element(cell);
          // Gauss-Newton for the closest point of the bilinear surface,
          // kept in the cell.
          Point<2> rs;
          for (unsigned int iteration = 0; iteration < 20; ++iteration)
            {
              const Tensor<1, 3> d = element.position(rs[0], rs[1], 0) - point;
              const Tensor<2, 3> J = element.jacobian(rs[0], rs[1], 0);
              Tensor<2, 2>       A;
              Tensor<1, 2>       b;
              for (unsigned int i = 0; i < 2; ++i)
                {
                  for (unsigned int m = 0; m < 3; ++m)
                    b[i] -= J[m][i] * d[m];
                  for (unsigned int j = 0; j < 2; ++j)
                    for (unsigned int m = 0; m < 3; ++m)
                      A[i][j] += J[m][i] * J[m][j];
                }
              const Tensor<1, 2> step = invert(A) * b;
              for (unsigned int i = 0; i < 2; ++i)
                rs[i] = std::clamp(rs[i] + step[i], -1., 1.);
              if (step.norm() < 1e-13)
                break;
            }
          const double gap = element.position(rs[0], rs[1], 0).distance(point);
          if (gap < distance - 1e-12 * cell->diameter())
            {
              distance = gap;
              best     = {cell, rs};
            }
        }
      if (distance == std::numeric_limits<double>::max())
        {
          std::ostringstream message;
          message << "the point (" << point
                  << ") is not near the shell mid-surface";
          throw std::runtime_error(message.str());
        }
      return best;
    }
  } // namespace Shell
} // namespace meshfrac
