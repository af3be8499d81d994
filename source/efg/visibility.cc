#include <algorithm>
#include <cmath>
#include <meshfrac/efg/visibility.h>

namespace meshfrac
{
  namespace EFG
  {
    using namespace dealii;
    namespace bgi = boost::geometry::index;

    namespace
    {
      /// Slab test: does the open segment a + t (b - a), 0 < t < 1, enter box?
      template <int dim>
      bool
      segment_enters_box(const Point<dim>       &a,
                         const Point<dim>       &b,
                         const BoundingBox<dim> &box)
      {
        double t_enter = 0, t_exit = 1;
        for (unsigned int d = 0; d < dim; ++d)
          {
            const double lower = box.get_boundary_points().first[d];
            const double upper = box.get_boundary_points().second[d];
            const double delta = b[d] - a[d];
            if (delta == 0)
              {
                if (a[d] <= lower || a[d] >= upper)
                  return false;
                continue;
              }
            double t0 = (lower - a[d]) / delta, t1 = (upper - a[d]) / delta;
            if (t0 > t1)
              std::swap(t0, t1);
            t_enter = std::max(t_enter, t0);
            t_exit  = std::min(t_exit, t1);
            if (t_enter >= t_exit)
              return false;
          }
        return true;
      }

      /// Moeller-Trumbore: does the segment cross the closed triangle at
      /// 0 < t < 1 (relative margin 1e-10 at both ends)?
      bool
      segment_crosses_triangle(const Point<3>                &a,
                               const Point<3>                &b,
                               const std::array<Point<3>, 3> &tri)
      {
        const Tensor<1, 3> e1 = tri[1] - tri[0], e2 = tri[2] - tri[0];
        const Tensor<1, 3> dir = b - a;
        const Tensor<1, 3> p   = cross_product_3d(dir, e2);
        const double       det = e1 * p;
        if (std::abs(det) <= 1e-14 * e1.norm() * e2.norm() * dir.norm())
          return false; // parallel to the facet's plane
        const Tensor<1, 3> s = a - tri[0];
        const double       u = (s * p) / det;
        if (u < 0 || u > 1)
          return false;
        const Tensor<1, 3> q = cross_product_3d(s, e1);
        const double       v = (dir * q) / det;
        if (v < 0 || u + v > 1)
          return false;
        const double t = (e2 * q) / det;
        return t > 1e-10 && t < 1 - 1e-10;
      }

      /// The point of the closed box nearest to @p x.
      template <int dim>
      Point<dim>
      nearest_point_of_box(const Point<dim> &x, const BoundingBox<dim> &box)
      {
        Point<dim> result;
        for (unsigned int d = 0; d < dim; ++d)
          result[d] = std::clamp(x[d],
                                 box.get_boundary_points().first[d],
                                 box.get_boundary_points().second[d]);
        return result;
      }

      /// The point of the closed triangle nearest to @p x (Ericson,
      /// Real-Time Collision Detection, 5.1.5: the Voronoi regions of the
      /// corners, the edges and the face).
      Point<3>
      nearest_point_of_triangle(const Point<3>                &x,
                                const std::array<Point<3>, 3> &tri)
      {
        const Point<3>    &a = tri[0], &b = tri[1], &c = tri[2];
        const Tensor<1, 3> ab = b - a, ac = c - a, ap = x - a;
        const double       d1 = ab * ap, d2 = ac * ap;
        if (d1 <= 0 && d2 <= 0)
          return a;
        const Tensor<1, 3> bp = x - b;
        const double       d3 = ab * bp, d4 = ac * bp;
        if (d3 >= 0 && d4 <= d3)
          return b;
        const double vc = d1 * d4 - d3 * d2;
        if (vc <= 0 && d1 >= 0 && d3 <= 0)
          return a + d1 / (d1 - d3) * ab;
        const Tensor<1, 3> cp = x - c;
        const double       d5 = ab * cp, d6 = ac * cp;
        if (d6 >= 0 && d5 <= d6)
          return c;
        const double vb = d5 * d2 - d1 * d6;
        if (vb <= 0 && d2 >= 0 && d6 <= 0)
          return a + d2 / (d2 - d6) * ac;
        const double va = d3 * d6 - d5 * d4;
        if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
          return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
        const double denominator = 1 / (va + vb + vc);
        return a + vb * denominator * ab + vc * denominator * ac;
      }
    } // namespace



    template <int dim>
    void
    Visibility<dim>::add_void(const BoundingBox<dim> &box,
                              const double            tolerance)
    {
      auto [lower, upper] = box.get_boundary_points();
      for (unsigned int d = 0; d < dim; ++d)
        {
          lower[d] += tolerance;
          upper[d] -= tolerance;
        }
      boxes.emplace_back(std::make_pair(lower, upper));
      is_facet.push_back(false);
      triangle_of.push_back(numbers::invalid_unsigned_int);
      tree.insert(std::make_pair(boxes.back(), boxes.size() - 1));
    }



    template <int dim>
    BoundingBox<dim>
    Visibility<dim>::add_facet(const std::array<Point<dim>, 3> &triangle)
    {
      static_assert(dim == 3, "crack facets are triangles in 3D");
      const BoundingBox<dim> box(
        std::vector<Point<dim>>(triangle.begin(), triangle.end()));
      boxes.push_back(box);
      is_facet.push_back(true);
      triangle_of.push_back(triangles.size());
      triangles.push_back(triangle);
      tree.insert(std::make_pair(box, boxes.size() - 1));
      return box;
    }



    template <int dim>
    void
    Visibility<dim>::serialize(Archive &archive)
    {
      archive.section("Visibility");
      archive &boxes &is_facet &triangles &triangle_of;
      if (archive.loading())
        {
          tree.clear();
          for (unsigned int k = 0; k < boxes.size(); ++k)
            tree.insert(std::make_pair(boxes[k], k));
        }
    }



    template <int dim>
    bool
    Visibility<dim>::may_block(const BoundingBox<dim> &box) const
    {
      return !boxes.empty() && tree.qbegin(bgi::intersects(box)) != tree.qend();
    }



    template <int dim>
    bool
    Visibility<dim>::blocked(const Point<dim> &a, const Point<dim> &b) const
    {
      if (boxes.empty())
        return false;
      const BoundingBox<dim> segment(std::vector<Point<dim>>{a, b});
      for (auto it = tree.qbegin(bgi::intersects(segment)); it != tree.qend();
           ++it)
        {
          const unsigned int o = it->second;
          if (is_facet[o] ?
                segment_crosses_triangle(a, b, triangles[triangle_of[o]]) :
                segment_enters_box(a, b, boxes[o]))
            return true;
        }
      return false;
    }



    template <int dim>
    std::optional<typename Visibility<dim>::ObstaclePoint>
    Visibility<dim>::nearest_point(const Point<dim>  &x,
                                   const double       radius,
                                   const unsigned int n_first) const
    {
      static_assert(dim == 3, "crack facets are triangles in 3D");
      BoundingBox<dim> reach(std::make_pair(x, x));
      reach.extend(radius);
      std::optional<ObstaclePoint> nearest;
      double                       distance = radius;
      for (auto it = tree.qbegin(bgi::intersects(reach)); it != tree.qend();
           ++it)
        if (const unsigned int o = it->second; o < n_first)
          {
            ObstaclePoint candidate;
            if (is_facet[o])
              {
                const auto &tri = triangles[triangle_of[o]];
                candidate.point = nearest_point_of_triangle(x, tri);
                candidate.normal =
                  cross_product_3d(tri[1] - tri[0], tri[2] - tri[0]);
                candidate.normal /= candidate.normal.norm();
              }
            else
              candidate.point = nearest_point_of_box(x, boxes[o]);
            if (x.distance(candidate.point) <= distance)
              {
                distance = x.distance(candidate.point);
                nearest  = candidate;
              }
          }
      return nearest;
    }



    void
    add_notch_slot(const Geometry::GeometryParameters &geometry,
                   Visibility<3>                      &visibility)
    {
      if (!geometry.has_notch())
        return;
      const double   w        = geometry.notch_width;
      const double   r_b      = geometry.notch_bottom_radius();
      const double   y_bottom = std::sqrt(r_b * r_b - 0.25 * w * w);
      const double   tol      = w * w / (4 * r_b);
      const Point<3> lower(geometry.notch_start(), y_bottom, -0.5 * w);
      const Point<3> upper(geometry.notch_end(),
                           geometry.outer_radius() + w,
                           0.5 * w);
      visibility.add_void(BoundingBox<3>(std::make_pair(lower, upper)), tol);
    }



    template class Visibility<3>;
  } // namespace EFG
} // namespace meshfrac
