#include <cmath>
#include <meshfrac/geometry/boundary_ids.h>
#include <meshfrac/geometry/tube_closed_form.h>

namespace meshfrac
{
  namespace Geometry
  {
    namespace
    {
      /// int_{-w/2}^{w/2} sqrt(r^2 - z^2) dz
      double
      chord_strip_integral(const double r, const double w)
      {
        const double h = 0.5 * w;
        return h * std::sqrt(r * r - h * h) + r * r * std::asin(h / r);
      }

      /// Length of the arc of radius r between the planes z = +-w/2.
      double
      strip_arc_length(const double r, const double w)
      {
        return 2 * r * std::asin(0.5 * w / r);
      }
    } // namespace



    double
    slot_cross_section_area(const GeometryParameters &g)
    {
      if (!g.has_notch())
        return 0;
      return chord_strip_integral(g.outer_radius(), g.notch_width) -
             chord_strip_integral(g.notch_bottom_radius(), g.notch_width);
    }



    double
    exact_material_volume(const GeometryParameters &g)
    {
      const double ro = g.outer_radius(), ri = g.inner_radius();
      return M_PI * (ro * ro - ri * ri) * g.tube_length -
             slot_cross_section_area(g) * g.notch_length;
    }



    std::map<dealii::types::boundary_id, double>
    exact_boundary_areas(const GeometryParameters &g)
    {
      const double ro = g.outer_radius(), ri = g.inner_radius();
      const double w = g.notch_width, rb = g.notch_bottom_radius();
      const double end_area = M_PI * (ro * ro - ri * ri);
      std::map<dealii::types::boundary_id, double> areas;
      areas[BoundaryIds::inner_surface] = 2 * M_PI * ri * g.tube_length;
      areas[BoundaryIds::outer_surface] = 2 * M_PI * ro * g.tube_length;
      areas[BoundaryIds::ignition_end]  = end_area;
      areas[BoundaryIds::far_end]       = end_area;
      areas[BoundaryIds::notch]         = 0;
      if (g.has_notch())
        {
          const double flank_depth = std::sqrt(ro * ro - 0.25 * w * w) -
                                     std::sqrt(rb * rb - 0.25 * w * w);
          areas[BoundaryIds::outer_surface] -=
            strip_arc_length(ro, w) * g.notch_length;
          areas[BoundaryIds::notch] =
            (2 * flank_depth + strip_arc_length(rb, w)) * g.notch_length +
            2 * slot_cross_section_area(g);
        }
      return areas;
    }
  } // namespace Geometry
} // namespace meshfrac
