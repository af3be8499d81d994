#include <deal.II/grid/tria_description.h>
#include <meshfrac/shell/parametric_surface.h>

namespace meshfrac
{
  namespace Shell
  {
    void
    create_parametric_surface(
      dealii::Triangulation<2, 3>                           &triangulation,
      const unsigned int                                     n_1,
      const unsigned int                                     n_2,
      const std::function<dealii::Point<3>(double, double)> &surface)
    {
      std::vector<dealii::Point<3>> vertices;
      for (unsigned int j = 0; j <= n_2; ++j)
        for (unsigned int i = 0; i <= n_1; ++i)
          vertices.push_back(surface(double(i) / n_1, double(j) / n_2));
      std::vector<dealii::CellData<2>> cells;
      for (unsigned int j = 0; j < n_2; ++j)
        for (unsigned int i = 0; i < n_1; ++i)
          {
            dealii::CellData<2> cell;
            const unsigned int  first = j * (n_1 + 1) + i;
            cell.vertices             = {first,
                                         first + 1,
                                         first + n_1 + 1,
                                         first + n_1 + 2};
            cells.push_back(cell);
          }
      triangulation.create_triangulation(vertices,
                                         cells,
                                         dealii::SubCellData());
    }
  } // namespace Shell
} // namespace meshfrac
