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
      result.upstream      = std::max(0., start - x_min);
      result.downstream    = std::max(0., x_max - end);
      result.angle_degrees = angle_max - angle_min;
      return result;
    }
  } // namespace Fracture
} // namespace meshfrac
