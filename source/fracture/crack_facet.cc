#include <algorithm>
#include <cmath>
#include <meshfrac/fracture/crack_facet.h>

namespace meshfrac
{
  namespace Fracture
  {
    using namespace dealii;

    std::array<Point<3>, CrackFacet::n_vertices>
    CrackFacet::vertices() const
    {
      // In-plane axes from the normal alone: t1 = normal x e_k with e_k the
      // coordinate axis least aligned with the normal.
      unsigned int k = 0;
      for (unsigned int d = 1; d < 3; ++d)
        if (std::abs(normal[d]) < std::abs(normal[k]))
          k = d;
      Tensor<1, 3> axis;
      axis[k]               = 1;
      Tensor<1, 3> t1       = cross_product_3d(normal, axis);
      t1                    = t1 / t1.norm();
      const Tensor<1, 3> t2 = cross_product_3d(normal, t1);

      std::array<Point<3>, n_vertices> result;
      for (unsigned int v = 0; v < n_vertices; ++v)
        {
          const double phi = 2 * M_PI * v / n_vertices;
          result[v] =
            centre + radius * (std::cos(phi) * t1 + std::sin(phi) * t2);
        }
      return result;
    }



    std::array<std::array<Point<3>, 3>, CrackFacet::n_vertices>
    CrackFacet::triangles() const
    {
      const auto                                      corners = vertices();
      std::array<std::array<Point<3>, 3>, n_vertices> result;
      for (unsigned int v = 0; v < n_vertices; ++v)
        result[v] = {{centre, corners[v], corners[(v + 1) % n_vertices]}};
      return result;
    }



    namespace
    {
      /**
       * The rectangle from @p from to @p to, 2 @p half_width wide in the
       * direction normal to both @p normal and the rectangle's axis, as two
       * triangles; empty if the end points coincide.
       */
      std::vector<std::array<Point<3>, 3>>
      strip(const Point<3>     &from,
            const Point<3>     &to,
            const double        half_width,
            const Tensor<1, 3> &normal)
      {
        const Tensor<1, 3> along  = to - from;
        const double       length = along.norm();
        if (!(length > 1e-12 * half_width))
          return {};
        const Tensor<1, 3> across =
          half_width * cross_product_3d(normal, along / length);
        const Point<3> a0 = from + across, a1 = from - across;
        const Point<3> b0 = to + across, b1 = to - across;
        return {{{a0, a1, b1}}, {{a0, b1, b0}}};
      }
    } // namespace



    std::vector<std::array<Point<3>, 3>>
    bridge_triangles(const CrackFacet &host, const CrackFacet &facet)
    {
      Tensor<1, 3> along = facet.centre - host.centre;
      along -= (along * host.normal) * host.normal;
      return strip(host.centre,
                   host.centre + along,
                   std::min(host.radius, facet.radius),
                   host.normal);
    }



    std::vector<std::array<Point<3>, 3>>
    junction_triangles(const CrackFacet &facet, const Point<3> &obstacle)
    {
      const Tensor<1, 3> along  = obstacle - facet.centre;
      const double       length = along.norm();
      // Within 45 degrees of the normal the obstacle lies across the
      // facet's plane, not ahead of it in the crack surface.
      if (!(length > 1e-12 * facet.radius) ||
          std::abs(along * facet.normal) > std::sqrt(0.5) * length)
        return {};
      return strip(facet.centre,
                   obstacle + (junction_overlap * facet.radius / length) * along,
                   facet.radius,
                   facet.normal);
    }
  } // namespace Fracture
} // namespace meshfrac
