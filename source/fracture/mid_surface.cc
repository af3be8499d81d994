#include <cmath>
#include <meshfrac/fracture/mid_surface.h>

namespace meshfrac
{
  namespace Fracture
  {
    using namespace dealii;

    namespace
    {
      /// The hoop direction of the cylinder at the angle @p phi from +y.
      Tensor<1, 3>
      hoop(const double phi)
      {
        return Tensor<1, 3>({0., -std::sin(phi), std::cos(phi)});
      }
    } // namespace



    MidSurface
    MidSurface::plane(const Point<3>     &origin,
                      const Tensor<1, 3> &normal,
                      const double        thickness)
    {
      MidSurface surface;
      surface.surface_shape  = Shape::plane;
      surface.origin         = origin;
      surface.plane_normal   = normal / normal.norm();
      surface.wall_thickness = thickness;
      return surface;
    }



    MidSurface
    MidSurface::cylinder(const double inner_radius, const double outer_radius)
    {
      MidSurface surface;
      surface.surface_shape  = Shape::cylinder;
      surface.inner_radius   = inner_radius;
      surface.radius         = 0.5 * (inner_radius + outer_radius);
      surface.wall_thickness = outer_radius - inner_radius;
      return surface;
    }



    double
    MidSurface::angle(const Point<3> &x) const
    {
      return surface_shape == Shape::cylinder ? std::atan2(x[2], x[1]) : 0.;
    }



    Point<3>
    MidSurface::project(const Point<3> &x) const
    {
      if (surface_shape == Shape::plane)
        return x - ((x - origin) * plane_normal) * plane_normal;
      const double phi = angle(x);
      return Point<3>(x[0], radius * std::cos(phi), radius * std::sin(phi));
    }



    Tensor<1, 3>
    MidSurface::normal(const Point<3> &x) const
    {
      if (surface_shape == Shape::plane)
        return plane_normal;
      const double phi = angle(x);
      return Tensor<1, 3>({0., std::cos(phi), std::sin(phi)});
    }



    Point<3>
    MidSurface::at_depth(const Point<3> &x, const double depth) const
    {
      return project(x) + (depth - 0.5) * wall_thickness * normal(x);
    }



    Point<3>
    MidSurface::advance(const Point<3>     &x,
                        const Tensor<1, 3> &direction,
                        const double        length) const
    {
      if (surface_shape == Shape::plane)
        return project(x + length * direction);
      const double phi = angle(x);
      const double phi_new =
        phi + length * (direction * hoop(phi)) / radius;
      return Point<3>(x[0] + length * direction[0],
                      radius * std::cos(phi_new),
                      radius * std::sin(phi_new));
    }



    Tensor<1, 3>
    MidSurface::transport(const Tensor<1, 3> &direction,
                          const Point<3>     &from,
                          const Point<3>     &to) const
    {
      if (surface_shape == Shape::plane)
        return direction;
      Tensor<1, 3> carried = (direction * hoop(angle(from))) * hoop(angle(to));
      carried[0]           = direction[0];
      return carried;
    }



    Tensor<1, 3>
    MidSurface::rotate(const Tensor<1, 3> &direction,
                       const Point<3>     &x,
                       const double        rotation) const
    {
      return std::cos(rotation) * direction +
             std::sin(rotation) * cross_product_3d(normal(x), direction);
    }



    std::array<std::array<Point<3>, 3>, 2>
    MidSurface::cut(const Point<3> &a, const Point<3> &b, const double reach)
      const
    {
      const Point<3> a_in  = a - reach * normal(a),
                     a_out = a + reach * normal(a),
                     b_in  = b - reach * normal(b),
                     b_out = b + reach * normal(b);
      return {{{{a_in, b_in, b_out}}, {{a_in, b_out, a_out}}}};
    }
  } // namespace Fracture
} // namespace meshfrac
