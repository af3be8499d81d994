#include <algorithm>
#include <cmath>
#include <meshfrac/fracture/crack_statistics.h>

namespace meshfrac
{
  namespace Fracture
  {
    namespace
    {
      using Point2 = std::array<double, 2>;

      double
      cross(const Point2 &o, const Point2 &a, const Point2 &b)
      {
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
      }

      /// Whether @p p lies inside the convex polygon @p q (either
      /// orientation, of non-zero area).
      template <std::size_t n>
      bool
      inside(const std::array<Point2, n> &q, const Point2 &p)
      {
        bool positive = false, negative = false;
        for (std::size_t k = 0; k < n; ++k)
          {
            const double c = cross(q[k], q[(k + 1) % n], p);
            positive |= c > 0;
            negative |= c < 0;
          }
        return !(positive && negative);
      }

      /// Whether the segments [a, b] and [c, d] cross (properly).
      bool
      cross_each_other(const Point2 &a,
                       const Point2 &b,
                       const Point2 &c,
                       const Point2 &d)
      {
        return (cross(a, b, c) > 0) != (cross(a, b, d) > 0) &&
               (cross(c, d, a) > 0) != (cross(c, d, b) > 0);
      }
    } // namespace



    std::vector<std::pair<double, double>>
    wall_angular_intervals(const CrackFacet &facet,
                           const double      inner_radius,
                           const double      outer_radius)
    {
      constexpr std::size_t n = CrackFacet::n_vertices;
      std::array<Point2, n> q;
      const auto            corners = facet.vertices();
      for (std::size_t k = 0; k < n; ++k)
        q[k] = {{corners[k][1], corners[k][2]}};

      // A projection without area (a facet in a plane through the axis's
      // direction) is a segment, which the ray test below cannot see: its
      // angles come from its edges' pieces in the wall.
      double area2 = 0, perimeter = 0;
      for (std::size_t k = 0; k < n; ++k)
        {
          const Point2 &a = q[k], &b = q[(k + 1) % n];
          area2 += a[0] * b[1] - a[1] * b[0];
          perimeter += std::hypot(b[0] - a[0], b[1] - a[1]);
        }
      const bool flat = std::abs(area2) <= 1e-9 * perimeter * perimeter;

      std::vector<std::pair<double, double>> intervals;
      // The angles at which the answer can change, in [0, 2 pi).
      std::vector<double> critical;
      const auto          angle = [](const Point2 &p) {
        return std::fmod(std::atan2(p[1], p[0]) + 2 * M_PI, 2 * M_PI);
      };
      for (std::size_t k = 0; k < n; ++k)
        {
          const Point2 &a = q[k], &b = q[(k + 1) % n];
          critical.push_back(angle(a));
          // Where the edge a + s (b - a), s in [0, 1], meets the circles.
          const double dy = b[0] - a[0], dz = b[1] - a[1];
          const double aa = dy * dy + dz * dz, bb = a[0] * dy + a[1] * dz;
          std::vector<double> crossings{0., 1.};
          for (const double radius : {inner_radius, outer_radius})
            {
              const double cc = a[0] * a[0] + a[1] * a[1] - radius * radius;
              const double discriminant = bb * bb - aa * cc;
              if (aa == 0 || discriminant < 0)
                continue;
              for (const double sign : {-1., 1.})
                {
                  const double s = (-bb + sign * std::sqrt(discriminant)) / aa;
                  if (s > 0 && s < 1)
                    {
                      crossings.push_back(s);
                      critical.push_back(
                        angle({{a[0] + s * dy, a[1] + s * dz}}));
                    }
                }
            }
          if (!flat)
            continue;
          // The edge's pieces in the wall (along a segment that misses the
          // origin the angle is monotone).
          std::sort(crossings.begin(), crossings.end());
          for (std::size_t j = 0; j + 1 < crossings.size(); ++j)
            {
              const double s = (crossings[j] + crossings[j + 1]) / 2;
              const double r = std::hypot(a[0] + s * dy, a[1] + s * dz);
              if (r < inner_radius || r > outer_radius)
                continue;
              const double from =
                angle({{a[0] + crossings[j] * dy, a[1] + crossings[j] * dz}});
              const double to = angle(
                {{a[0] + crossings[j + 1] * dy, a[1] + crossings[j + 1] * dz}});
              const double span = std::remainder(to - from, 2 * M_PI);
              intervals.emplace_back(std::min(from, from + span),
                                     std::abs(span));
            }
        }
      std::sort(critical.begin(), critical.end());

      for (std::size_t j = 0; j < critical.size(); ++j)
        {
          const double from = critical[j];
          const double to =
            j + 1 < critical.size() ? critical[j + 1] : critical[0] + 2 * M_PI;
          if (!(to > from))
            continue;
          // Does the ray's piece in the wall at the middle angle meet the
          // polygon?
          const double middle = (from + to) / 2;
          const Point2 in{
            {inner_radius * std::cos(middle), inner_radius * std::sin(middle)}};
          const Point2 out{
            {outer_radius * std::cos(middle), outer_radius * std::sin(middle)}};
          bool meets = inside(q, in) || inside(q, out);
          for (std::size_t k = 0; k < n && !meets; ++k)
            meets = cross_each_other(in, out, q[k], q[(k + 1) % n]);
          if (meets)
            intervals.emplace_back(from, to - from);
        }
      return intervals;
    }



    CrackStatistics
    CrackStatistics::measure(const std::vector<CrackFacet> &facets,
                             const double                   start,
                             const double                   end,
                             const double                   inner_radius,
                             const double                   outer_radius)
    {
      CrackStatistics result;
      if (facets.empty())
        return result;
      const CrackFacet *first = &facets[0], *last = &facets[0];
      double            angle_min = 180, angle_max = -180;
      std::vector<std::pair<double, double>> intervals;
      for (const CrackFacet &facet : facets)
        {
          result.area += facet.tributary_area;
          // The farthest facets; of equal reach, the one that failed first.
          const double x = facet.centre[0];
          if (x < first->centre[0] ||
              (x == first->centre[0] && facet.time < first->time))
            first = &facet;
          if (x > last->centre[0] ||
              (x == last->centre[0] && facet.time < last->time))
            last = &facet;
          const double angle =
            std::atan2(facet.centre[2], facet.centre[1]) * 180 / M_PI;
          angle_min = std::min(angle_min, angle);
          angle_max = std::max(angle_max, angle);
          for (const auto &interval :
               wall_angular_intervals(facet, inner_radius, outer_radius))
            intervals.push_back(interval);
        }
      result.circumferential_extent = angular_coverage(intervals);
      result.upstream               = std::max(0., start - first->centre[0]);
      result.downstream             = std::max(0., last->centre[0] - end);
      result.upstream_time          = first->time;
      result.downstream_time        = last->time;
      result.angle_degrees          = angle_max - angle_min;
      return result;
    }



    double
    CrackStatistics::front_speed(const CrackStatistics &before,
                                 const CrackStatistics &after)
    {
      double speed = 0;
      if (after.upstream > before.upstream &&
          after.upstream_time > before.upstream_time)
        speed = (after.upstream - before.upstream) /
                (after.upstream_time - before.upstream_time);
      if (after.downstream > before.downstream &&
          after.downstream_time > before.downstream_time)
        speed = std::max(speed,
                         (after.downstream - before.downstream) /
                           (after.downstream_time - before.downstream_time));
      return speed;
    }



    double
    angular_coverage(const std::vector<std::pair<double, double>> &intervals)
    {
      // Each interval from a start in [0, 2 pi), split where it passes
      // 2 pi; then the length of the union of the sorted pieces.
      std::vector<std::pair<double, double>> pieces;
      for (const auto &[from, span] : intervals)
        {
          const double start =
            std::fmod(std::fmod(from, 2 * M_PI) + 2 * M_PI, 2 * M_PI);
          const double end = start + std::min(span, 2 * M_PI);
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
