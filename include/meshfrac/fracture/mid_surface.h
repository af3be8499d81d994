#ifndef meshfrac_fracture_mid_surface_h
#define meshfrac_fracture_mid_surface_h

#include <array>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

namespace meshfrac
{
  namespace Fracture
  {
    /**
     * The mid-surface of a thin wall, on which the through cracks of the
     * crack-tip model are tracked (doc/theory.md section 4.9): a plane, or a
     * cylinder about the x axis (the tube). A point of the surface moves
     * along a tangent direction of fixed surface coordinates (a straight
     * line on the plane, a helix on the cylinder: the geodesics), and a
     * crack segment between two surface points cuts the wall through its
     * thickness, along the normals at its ends.
     */
    class MidSurface
    {
    public:
      /// The kind of surface.
      enum class Shape
      {
        /// A plane (see plane()).
        plane,
        /// A cylinder about the x axis (see cylinder()).
        cylinder
      };

      /// The plane through @p origin with unit normal @p normal of a wall of
      /// thickness @p thickness centred on it.
      static MidSurface
      plane(const dealii::Point<3>     &origin,
            const dealii::Tensor<1, 3> &normal,
            double                      thickness);

      /// The cylinder about the x axis midway between the wall's inner and
      /// outer radius.
      static MidSurface
      cylinder(double inner_radius, double outer_radius);

      /// The kind of surface.
      Shape
      shape() const
      {
        return surface_shape;
      }

      /// The thickness of the wall [m].
      double
      thickness() const
      {
        return wall_thickness;
      }

      /// The point of the surface nearest to @p x.
      dealii::Point<3>
      project(const dealii::Point<3> &x) const;

      /// The unit normal at (the projection of) @p x: outwards on the
      /// cylinder.
      dealii::Tensor<1, 3>
      normal(const dealii::Point<3> &x) const;

      /// The point at the fraction @p depth of the thickness from the inner
      /// face (0) to the outer face (1) on the normal through @p x.
      dealii::Point<3>
      at_depth(const dealii::Point<3> &x, double depth) const;

      /// The surface point reached from the surface point @p x by the arc
      /// length @p length along the unit tangent @p direction (kept in the
      /// surface's coordinates: a helix on the cylinder).
      dealii::Point<3>
      advance(const dealii::Point<3>     &x,
              const dealii::Tensor<1, 3> &direction,
              double                      length) const;

      /// The tangent @p direction at @p from carried to @p to with the same
      /// surface coordinates (axial and hoop components on the cylinder).
      dealii::Tensor<1, 3>
      transport(const dealii::Tensor<1, 3> &direction,
                const dealii::Point<3>     &from,
                const dealii::Point<3>     &to) const;

      /// The unit tangent @p direction at @p x rotated by @p angle about the
      /// normal (counter-clockwise seen from the normal's side).
      dealii::Tensor<1, 3>
      rotate(const dealii::Tensor<1, 3> &direction,
             const dealii::Point<3>     &x,
             double                      angle) const;

      /**
       * The wall cut along the segment from the surface point @p a to @p b:
       * two triangles spanning the normals at both ends from a distance
       * @p reach below the surface to @p reach above it (more than half the
       * thickness, so that lines of sight between points of the wall's
       * faces are cut too). Consecutive segments share their edges.
       */
      std::array<std::array<dealii::Point<3>, 3>, 2>
      cut(const dealii::Point<3> &a, const dealii::Point<3> &b, double reach)
        const;

      /// The angle about the x axis from +y towards +z of @p x [rad] (the
      /// notch is at 0), for the cylinder; 0 on the plane.
      double
      angle(const dealii::Point<3> &x) const;

    private:
      Shape                surface_shape  = Shape::plane;
      double               wall_thickness = 0;
      dealii::Point<3>     origin;
      dealii::Tensor<1, 3> plane_normal;
      double               radius = 0, inner_radius = 0;
    };
  } // namespace Fracture
} // namespace meshfrac

#endif
