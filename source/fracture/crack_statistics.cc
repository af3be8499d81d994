#include <algorithm>
#include <cmath>
#include <meshfrac/fracture/crack_statistics.h>

namespace meshfrac
{
  namespace Fracture
  {
    CrackStatistics
    CrackStatistics::measure(const std::vector<CrackFacet> &facets,
                             const double                   start,
                             const double                   end)
    {
      CrackStatistics result;
      if (facets.empty())
        return result;
      double x_min = facets[0].centre[0], x_max = x_min;
      double angle_min = 180, angle_max = -180;
      for (const CrackFacet &facet : facets)
        {
          result.area += facet.tributary_area;
          x_min = std::min(x_min, facet.centre[0]);
          x_max = std::max(x_max, facet.centre[0]);
          const double angle =
            std::atan2(facet.centre[2], facet.centre[1]) * 180 / M_PI;
          angle_min = std::min(angle_min, angle);
          angle_max = std::max(angle_max, angle);
        }
      std::vector<std::pair<double, double>> intervals;
      for (const CrackFacet &facet : facets)
        {
          // The corners' angles relative to the centre's (no facet spans
          // half the circumference).
          const double centre = std::atan2(facet.centre[2], facet.centre[1]);
          double       low = 0, high = 0;
          for (const auto &corner : facet.vertices())
            {
              const double relative = std::remainder(
                std::atan2(corner[2], corner[1]) - centre, 2 * M_PI);
              low  = std::min(low, relative);
              high = std::max(high, relative);
            }
          intervals.emplace_back(centre + low, high - low);
        }
      result.circumferential_extent = angular_coverage(intervals);
      result.upstream      = std::max(0., start - x_min);
      result.downstream    = std::max(0., x_max - end);
      result.angle_degrees = angle_max - angle_min;
      return result;
    }



    double
    angular_coverage(const std::vector<std::pair<double, double>> &intervals)
    {
      // Each interval from a start in [0, 2 pi), split where it passes
      // 2 pi; then the length of the union of the sorted pieces.
      std::vector<std::pair<double, double>> pieces;
      for (const auto &[from, span] : intervals)
        {
          const double start = std::fmod(std::fmod(from, 2 * M_PI) + 2 * M_PI,
                                         2 * M_PI);
          const double end   = start + std::min(span, 2 * M_PI);
          if (end > 2 * M_PI)
            {
              pieces.emplace_back(start, 2 * M_PI);
              pieces.emplace_back(0., end - 2 * M_PI);
            }
          else
            pieces.emplace_back(start, end);
        }
      std::sort(pieces.begin(), pieces.end());
      double covered = 0, reach = -1;
      for (const auto &[start, end] : pieces)
        {
          if (start > reach)
            covered += end - start;
          else if (end > reach)
            covered += end - reach;
          reach = std::max(reach, end);
        }
      return covered / (2 * M_PI);
    }
  } // namespace Fracture
} // namespace meshfrac
