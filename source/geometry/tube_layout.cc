#include <algorithm>
#include <cmath>
#include <gmsh.h>
#include <meshfrac/geometry/axial_grading.h>
#include <meshfrac/geometry/tube_layout.h>
#include <stdexcept>

namespace meshfrac
{
  namespace Geometry
  {
    GmshSession::GmshSession(const std::string &model_name)
    {
      gmsh::initialize();
      gmsh::option::setNumber("General.Terminal", 0);
      gmsh::option::setNumber("General.Verbosity", 1);
      gmsh::model::add(model_name);
    }



    GmshSession::~GmshSession()
    {
      gmsh::finalize();
    }



    namespace
    {
      /// The cells of Cell size along each half of the circumference
      /// beside the slot sector of @p layout.
      void
      set_half_cells(const GeometryParameters &g, CrossSectionLayout &layout)
      {
        const double mean_radius =
          0.5 * (g.inner_radius() + g.outer_radius());
        const double half_arc =
          mean_radius *
          (M_PI - std::asin(0.5 * layout.slot_sector_width / mean_radius));
        layout.half_cells =
          std::max(2, static_cast<int>(std::ceil(half_arc / g.cell_size)));
      }
    } // namespace



    CrossSectionLayout
    cross_section_layout(const GeometryParameters &g)
    {
      CrossSectionLayout layout;
      const int          n = g.cells_through_thickness;
      if (g.has_notch())
        {
          const int notch_cells =
            std::max(1,
                     static_cast<int>(
                       std::lround(n * g.notch_depth / g.wall_thickness)));
          layout.radii      = {g.inner_radius(),
                               g.notch_bottom_radius(),
                               g.outer_radius()};
          layout.band_cells = {std::max(1, n - notch_cells), notch_cells};
          layout.slot_sector_width = g.notch_width;
          layout.slot_sector_cells = g.cells_across_notch;
          layout.notch_band        = 1;
        }
      else
        {
          layout.radii             = {g.inner_radius(), g.outer_radius()};
          layout.band_cells        = {n};
          layout.slot_sector_cells = 1;
          layout.slot_sector_width =
            std::min(g.cell_size, 0.5 * g.outer_radius());
          layout.notch_band = -1;
        }
      set_half_cells(g, layout);
      return layout;
    }



    std::array<double, 3>
    widened_slot_sector(const GeometryParameters   &g,
                        const std::array<double, 3> &x)
    {
      const double w = g.notch_width,
                   W = g.cells_across_notch * g.cell_size;
      const double d = std::max({0., g.notch_start() - x[0],
                                 x[0] - g.notch_end()});
      const double r = std::hypot(x[1], x[2]);
      if (!g.has_notch() || W <= w || d == 0 || r < 0.5 * W)
        return x;
      const double width = w + std::min(1., d / (2 * g.cell_size)) * (W - w);
      const double from = std::asin(0.5 * w / r), to = std::asin(0.5 * width / r);
      const double theta = std::atan2(x[2], x[1]), angle = std::abs(theta);
      const double moved =
        angle <= from ? angle * to / from :
                        to + (angle - from) * (M_PI - to) / (M_PI - from);
      const double turned = std::copysign(moved, theta);
      return {{x[0], r * std::cos(turned), r * std::sin(turned)}};
    }



    CrossSectionLayout
    mid_surface_layout(const GeometryParameters &g)
    {
      CrossSectionLayout layout = cross_section_layout(g);
      if (g.has_notch() &&
          g.shell_notch_strip == GeometryParameters::ShellNotchStrip::one_cell)
        {
          layout.slot_sector_width = g.shell_strip_width();
          layout.slot_sector_cells = 1;
          set_half_cells(g, layout);
        }
      return layout;
    }



    std::vector<AxialSegment>
    axial_segments(const GeometryParameters &g)
    {
      const double fine   = g.cell_size;
      const double coarse = g.coarse_cell_size();
      const double a = g.has_notch() ? g.notch_start() : 0.5 * g.tube_length;
      const double b = g.has_notch() ? g.notch_end() : 0.5 * g.tube_length;
      std::vector<AxialSegment> segments;
      const auto                before = graded_cell_lengths(
        a, fine, coarse, g.grading_ratio, g.refined_zone_length);
      segments.push_back({a, normalised_layer_heights(before, true)});
      if (g.has_notch())
        segments.push_back(
          {b - a,
           normalised_layer_heights(
             graded_cell_lengths(b - a, fine, fine, 1, b - a), false)});
      const double rest  = g.tube_length - b;
      const auto   after = graded_cell_lengths(
        rest, fine, coarse, g.grading_ratio, g.refined_zone_length);
      segments.push_back({rest, normalised_layer_heights(after, false)});
      return segments;
    }



    TubeCircle
    add_tube_circle(const int                 centre,
                    const double              radius,
                    const CrossSectionLayout &layout)
    {
      namespace geo       = gmsh::model::geo;
      const double half_w = 0.5 * layout.slot_sector_width;
      const double y      = std::sqrt(radius * radius - half_w * half_w);
      TubeCircle   circle;
      circle.plus  = geo::addPoint(0, y, half_w);
      circle.minus = geo::addPoint(0, y, -half_w);
      circle.pi    = geo::addPoint(0, -radius, 0);
      circle.slot  = geo::addCircleArc(circle.minus, centre, circle.plus);
      circle.upper = geo::addCircleArc(circle.plus, centre, circle.pi);
      circle.lower = geo::addCircleArc(circle.pi, centre, circle.minus);
      geo::mesh::setTransfiniteCurve(circle.slot, layout.slot_sector_cells + 1);
      geo::mesh::setTransfiniteCurve(circle.upper, layout.half_cells + 1);
      geo::mesh::setTransfiniteCurve(circle.lower, layout.half_cells + 1);
      return circle;
    }



    std::vector<std::vector<int>>
    extrude_through_segments(const int                        dim,
                             std::vector<int>                &section,
                             const std::vector<AxialSegment> &segments)
    {
      // gmsh returns, per source entity, the top, the extruded entity and
      // the laterals (one per boundary entity of the source).
      const unsigned int            stride = dim == 2 ? 6 : 4;
      std::vector<std::vector<int>> bodies;
      for (const AxialSegment &segment : segments)
        {
          gmsh::vectorpair sources, extruded;
          for (const int entity : section)
            sources.emplace_back(dim, entity);
          const std::vector<int> layers(segment.heights.size(), 1);
          gmsh::model::geo::extrude(sources,
                                    segment.length,
                                    0,
                                    0,
                                    extruded,
                                    layers,
                                    segment.heights,
                                    true);
          if (extruded.size() != stride * section.size())
            throw std::runtime_error(
              "gmsh: unexpected result of the extrusion");
          bodies.emplace_back();
          for (unsigned int i = 0; i < section.size(); ++i)
            {
              section[i] = extruded[stride * i].second;
              bodies.back().push_back(extruded[stride * i + 1].second);
            }
        }
      return bodies;
    }
  } // namespace Geometry
} // namespace meshfrac
