#include <algorithm>
#include <cmath>
#include <deal.II/base/exceptions.h>
#include <limits>
#include <meshfrac/fracture/through_cracks.h>

namespace meshfrac
{
  namespace Fracture
  {
    using namespace dealii;

    ThroughCracks::ThroughCracks(const MidSurface &surface,
                                 const double      segment_length,
                                 const double      join_distance)
      : mid_surface(surface)
      , length(segment_length)
      , join_distance(join_distance)
    {
      AssertThrow(segment_length > 0 && join_distance < segment_length,
                  ExcMessage("the crack segment length must be positive "
                             "and larger than the join distance"));
      if (surface.shape() == MidSurface::Shape::plane)
        {
          // Any orthonormal pair of the plane.
          const Tensor<1, 3> n = surface.normal(Point<3>());
          Tensor<1, 3>       helper;
          helper[std::abs(n[0]) < 0.9 ? 0 : 1] = 1;
          axis_u                               = cross_product_3d(n, helper);
          axis_u /= axis_u.norm();
          axis_v = cross_product_3d(n, axis_u);
        }
    }



    std::array<double, 2>
    ThroughCracks::coordinates(const Point<3> &x) const
    {
      if (mid_surface.shape() == MidSurface::Shape::plane)
        return {{Tensor<1, 3>(x) * axis_u, Tensor<1, 3>(x) * axis_v}};
      const Point<3> p = mid_surface.project(x);
      return {{p[0], std::hypot(p[1], p[2]) * mid_surface.angle(p)}};
    }



    ThroughCracks::Segment
    ThroughCracks::add_segment(const Point<3> &a,
                               const Point<3> &b,
                               const double    time)
    {
      all_segments.push_back({a, b, time});
      return all_segments.back();
    }



    std::vector<ThroughCracks::Segment>
    ThroughCracks::add_crack(const std::vector<Point<3>> &points,
                             const bool                   both_ends,
                             const double                 time)
    {
      AssertThrow(points.size() >= 2,
                  ExcMessage("a crack needs at least two points"));
      std::vector<Point<3>> path;
      for (const Point<3> &x : points)
        path.push_back(mid_surface.project(x));
      std::vector<Segment> added;
      for (unsigned int i = 0; i + 1 < path.size(); ++i)
        added.push_back(add_segment(path[i], path[i + 1], time));

      const auto new_tip = [&](const std::vector<Point<3>> &tip_path) {
        Tip tip;
        tip.path             = tip_path;
        tip.position         = tip_path.back();
        Tensor<1, 3>       d = tip_path.back() - tip_path[tip_path.size() - 2];
        const Tensor<1, 3> n = mid_surface.normal(tip.position);
        d -= (d * n) * n;
        tip.direction         = d / d.norm();
        tip.initial_direction = tip.direction;
        tip.born = tip.last_advance = tip.previous_advance = time;
        all_tips.push_back(tip);
      };
      new_tip(path);
      if (both_ends)
        new_tip(std::vector<Point<3>>(path.rbegin(), path.rend()));
      return added;
    }



    std::vector<ThroughCracks::Segment>
    ThroughCracks::add_seed(const Point<3>     &x,
                            const Tensor<1, 3> &direction,
                            const double        time)
    {
      const Point<3>     centre = mid_surface.project(x);
      const Tensor<1, 3> n      = mid_surface.normal(centre);
      Tensor<1, 3>       d      = direction - (direction * n) * n;
      d /= d.norm();
      return add_crack({mid_surface.advance(centre, -d, 0.5 * length),
                        mid_surface.advance(centre, d, 0.5 * length)},
                       true,
                       time);
    }



    std::vector<ThroughCracks::PathPoint>
    ThroughCracks::behind(const unsigned int         tip,
                          const std::vector<double> &distances) const
    {
      const std::vector<Point<3>> &path = all_tips[tip].path;
      std::vector<PathPoint>       result;
      for (const double r : distances)
        {
          double       remaining = r;
          unsigned int i         = path.size() - 1;
          // Walk back over whole segments.
          while (i > 0 && path[i].distance(path[i - 1]) < remaining)
            {
              remaining -= path[i].distance(path[i - 1]);
              --i;
            }
          // On the segment path[i-1] -- path[i] (or beyond the far end, on
          // the extension of the first segment).
          const unsigned int j     = std::max(i, 1u);
          Tensor<1, 3>       chord = path[j] - path[j - 1];
          const double       l     = chord.norm();
          chord /= l;
          const Point<3> x = mid_surface.project(path[i] - remaining * chord);
          const Tensor<1, 3> n = mid_surface.normal(x);
          Tensor<1, 3>       d = chord - (chord * n) * n;
          result.push_back({x, d / d.norm()});
        }
      return result;
    }



    double
    ThroughCracks::first_contact(const Point<3> &a, const Point<3> &b) const
    {
      const auto   pa     = coordinates(a);
      auto         pb     = coordinates(b);
      const double period = mid_surface.shape() == MidSurface::Shape::cylinder ?
                              2 * M_PI * std::hypot(a[1], a[2]) :
                              0.;
      // Unwrap b next to a: a segment across the angle +-pi (opposite the
      // notch) is short, not one that runs round the whole tube.
      if (period > 0)
        pb[1] += period * std::round((pa[1] - pb[1]) / period);
      const double tolerance = 1e-9 * length;
      double       first     = std::numeric_limits<double>::max();
      for (const Segment &segment : all_segments)
        {
          // A segment that starts or ends at a is the tip's own or a
          // sibling's: not a contact.
          if (segment.a.distance(a) < tolerance ||
              segment.b.distance(a) < tolerance)
            continue;
          auto pc = coordinates(segment.a), pd = coordinates(segment.b);
          if (period > 0)
            {
              // Unwrap the angle coordinate next to a.
              pc[1] += period * std::round((pa[1] - pc[1]) / period);
              pd[1] += period * std::round((pc[1] - pd[1]) / period);
            }
          // a + s (b - a) = c + t (d - c).
          const std::array<double, 2> e = {{pb[0] - pa[0], pb[1] - pa[1]}},
                                      f = {{pd[0] - pc[0], pd[1] - pc[1]}},
                                      g = {{pc[0] - pa[0], pc[1] - pa[1]}};
          const double det              = e[0] * f[1] - e[1] * f[0];
          if (std::abs(det) > 1e-14 * length * length)
            {
              const double s_ab = (g[0] * f[1] - g[1] * f[0]) / det;
              const double t_cd = (g[0] * e[1] - g[1] * e[0]) / det;
              if (s_ab > 1e-6 && s_ab <= 1 && t_cd >= 0 && t_cd <= 1)
                first = std::min(first, s_ab);
            }
          // The new end within the join distance of the segment.
          const double f2 = f[0] * f[0] + f[1] * f[1];
          const double t =
            std::clamp(((pb[0] - pc[0]) * f[0] + (pb[1] - pc[1]) * f[1]) / f2,
                       0.,
                       1.);
          if (std::hypot(pb[0] - pc[0] - t * f[0], pb[1] - pc[1] - t * f[1]) <
              join_distance)
            first = std::min(first, 1.);
        }
      return first;
    }



    ThroughCracks::Segment
    ThroughCracks::advance(const unsigned int tip_index,
                           const double       angle,
                           const double       time)
    {
      Tip &tip = all_tips[tip_index];
      Assert(tip.active, ExcMessage("an inactive tip cannot advance"));
      const Tensor<1, 3> d =
        mid_surface.rotate(tip.direction, tip.position, angle);
      Point<3>     b       = mid_surface.advance(tip.position, d, length);
      const double contact = first_contact(tip.position, b);
      if (contact <= 1)
        {
          // End on the crack met: at the crossing, or (for a near miss)
          // at the full length, and the tip is joined.
          b          = mid_surface.advance(tip.position, d, contact * length);
          tip.active = false;
        }
      const Segment segment = add_segment(tip.position, b, time);
      tip.direction         = mid_surface.transport(d, tip.position, b);
      tip.grown += tip.position.distance(b);
      tip.position = b;
      tip.path.push_back(b);
      tip.previous_advance = tip.last_advance;
      tip.last_advance     = time;
      // The turn from the initial direction in the surface's coordinates.
      const Tensor<1, 3> initial =
        mid_surface.transport(tip.initial_direction, tip.path.front(), b);
      tip.largest_turn =
        std::max(tip.largest_turn,
                 std::acos(std::clamp(initial * tip.direction /
                                        (initial.norm() * tip.direction.norm()),
                                      -1.,
                                      1.)));
      return segment;
    }



    std::vector<ThroughCracks::Segment>
    ThroughCracks::branch(const unsigned int tip,
                          const double       angle,
                          const double       half_angle,
                          const double       time)
    {
      all_tips.push_back(all_tips[tip]);
      const unsigned int second = all_tips.size() - 1;
      return {advance(tip, angle - half_angle, time),
              advance(second, angle + half_angle, time)};
    }



    void
    ThroughCracks::deactivate(const unsigned int tip)
    {
      all_tips[tip].active = false;
    }



    double
    ThroughCracks::distance_to_cracks(const Point<3> &x) const
    {
      const Point<3> p    = mid_surface.project(x);
      double         best = std::numeric_limits<double>::infinity();
      for (const Segment &s : all_segments)
        {
          const Tensor<1, 3> e = s.b - s.a;
          const double       t = std::clamp((p - s.a) * e / (e * e), 0., 1.);
          best                 = std::min(best, p.distance(s.a + t * e));
        }
      return best;
    }



    void
    ThroughCracks::serialize(Archive &archive)
    {
      archive.section("ThroughCracks");
      archive &all_tips &all_segments;
    }
  } // namespace Fracture
} // namespace meshfrac
