// graded_cell_lengths(): the cells fill the segment exactly, keep the fine
// size over the refined zone, grow by at most the grading ratio between
// neighbours and never exceed the coarse size, up to the one common scale
// factor that makes them fit (which is within half a cell of 1, i.e. within
// coarse/(2 length) for these segments).

#include "tests.h"

#include <meshfrac/geometry/axial_grading.h>
#include <numeric>

int
main()
{
  meshfrac_test::Log log;
  using meshfrac::Geometry::graded_cell_lengths;

  struct Case
  {
    double length, fine, coarse, ratio, fine_length;
  };
  for (const Case &c : {Case{0.457, 1e-3, 1e-2, 1.2, 0.02},
                        Case{0.1, 2e-3, 2e-3, 1.0, 0.0},
                        Case{0.0127, 5e-4, 4e-3, 1.1, 0.05}})
    {
      const auto cells =
        graded_cell_lengths(c.length, c.fine, c.coarse, c.ratio, c.fine_length);
      const double sum   = std::accumulate(cells.begin(), cells.end(), 0.);
      const double scale = cells.front() / c.fine;
      // Lengths in mm: numdiff's absolute tolerance 1e-6 then pins them to
      // 8 digits.
      log << "segment [mm] " << c.length * 1e3 << ": " << cells.size()
          << " cells, first " << cells.front() * 1e3 << ", last "
          << cells.back() * 1e3 << ", scale " << scale << '\n';
      log.check(std::abs(sum - c.length) < 1e-14 * c.length,
                "cells add up to the length");
      log.check(std::abs(scale - 1) <= c.coarse / (2 * c.length) + 1e-12,
                "common scale factor within half a coarse cell");
      bool graded = true, capped = true;
      for (unsigned int i = 1; i < cells.size(); ++i)
        {
          graded = graded && cells[i] <= c.ratio * cells[i - 1] * (1 + 1e-12) &&
                   cells[i] >= cells[i - 1] * (1 - 1e-12);
          capped = capped && cells[i] <= c.coarse * scale * (1 + 1e-12);
        }
      log.check(graded,
                "neighbours grow by at most the ratio and never shrink");
      log.check(capped, "no cell exceeds the coarse size");
      double position = 0;
      bool   fine     = true;
      for (const double cell : cells)
        {
          if (position + cell <= c.fine_length)
            fine = fine && std::abs(cell - c.fine * scale) < 1e-12 * c.fine;
          position += cell;
        }
      log.check(fine, "the refined zone keeps the fine size");
    }
  return log.status();
}
