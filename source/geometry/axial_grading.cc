#include <algorithm>
#include <meshfrac/geometry/axial_grading.h>
#include <numeric>

namespace meshfrac
{
  namespace Geometry
  {
    std::vector<double>
    graded_cell_lengths(const double length,
                        const double fine,
                        const double coarse,
                        const double ratio,
                        const double fine_length)
    {
      std::vector<double> cells;
      double              position = 0;
      double              size     = fine;
      while (true)
        {
          if (position >= fine_length)
            size = std::min(coarse, size * ratio);
          // Take the cell if more than half of it fits (rounding to the
          // nearest number of cells), then rescale all cells below.
          if (position + 0.5 * size > length && !cells.empty())
            break;
          cells.push_back(size);
          position += size;
        }
      const double scale =
        length / std::accumulate(cells.begin(), cells.end(), 0.);
      for (double &cell : cells)
        cell *= scale;
      return cells;
    }



    std::vector<double>
    normalised_layer_heights(const std::vector<double> &cell_lengths,
                             const bool                 reverse)
    {
      std::vector<double> cells = cell_lengths;
      if (reverse)
        std::reverse(cells.begin(), cells.end());
      const double total = std::accumulate(cells.begin(), cells.end(), 0.);
      std::vector<double> heights;
      double              sum = 0;
      for (const double cell : cells)
        {
          sum += cell;
          heights.push_back(sum / total);
        }
      heights.back() = 1.0;
      return heights;
    }
  } // namespace Geometry
} // namespace meshfrac
