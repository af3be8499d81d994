#include <algorithm>
#include <cmath>
#include <gmsh.h>
#include <map>
#include <meshfrac/geometry/axial_grading.h>
#include <meshfrac/geometry/boundary_ids.h>
#include <meshfrac/geometry/notched_tube_mesher.h>
#include <stdexcept>
#include <vector>

namespace meshfrac
{
  namespace Geometry
  {
    namespace
    {
      namespace geo = gmsh::model::geo;

      /// Closes the gmsh session when it goes out of scope, also on errors.
      struct GmshSession
      {
        GmshSession()
        {
          gmsh::initialize();
          gmsh::option::setNumber("General.Terminal", 0);
          gmsh::option::setNumber("General.Verbosity", 1);
          gmsh::model::add("notched_tube");
        }
        ~GmshSession()
        {
          gmsh::finalize();
        }
      };

      /**
       * The cell counts of the cross-section that GeometryParameters imply.
       */
      struct CrossSectionLayout
      {
        /// Radii of the band boundaries, inside out.
        std::vector<double> radii;
        /// Cells through each band.
        std::vector<int> band_cells;
        /// Width of the slot sector (the real slot, or one cell without notch).
        double slot_sector_width;
        int    slot_sector_cells;
        /// Cells along each half of the rest of the circumference.
        int half_cells;
        /// Index of the band that the notch cuts away (or -1).
        int notch_band;
      };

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
        const double mean_radius = 0.5 * (g.inner_radius() + g.outer_radius());
        const double half_arc =
          mean_radius *
          (M_PI - std::asin(0.5 * layout.slot_sector_width / mean_radius));
        layout.half_cells =
          std::max(2, static_cast<int>(std::ceil(half_arc / g.cell_size)));
        return layout;
      }

      /**
       * The axial segments: [0, a], [a, b], [b, L] with a, b the notch ends
       * (or the tube centre twice... without notch: [0, L/2], [L/2, L]) and the
       * normalised layer heights of each.
       */
      struct AxialSegment
      {
        double              length;
        std::vector<double> heights;
      };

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

      /**
       * The cross-section at x = 0: points, arcs and lines of the patches.
       * Returns the surface tags, three per band: slot sector, upper half,
       * lower half.
       */
      std::vector<int>
      build_cross_section(const CrossSectionLayout &layout)
      {
        const int    centre = geo::addPoint(0, 0, 0);
        const double half_w = 0.5 * layout.slot_sector_width;
        const auto   n_r    = layout.radii.size();

        // Points per radius: flank +, flank -, angle pi.
        std::vector<int> p_plus(n_r), p_minus(n_r), p_pi(n_r);
        for (unsigned int k = 0; k < n_r; ++k)
          {
            const double r = layout.radii[k];
            const double y = std::sqrt(r * r - half_w * half_w);
            p_plus[k]      = geo::addPoint(0, y, half_w);
            p_minus[k]     = geo::addPoint(0, y, -half_w);
            p_pi[k]        = geo::addPoint(0, -r, 0);
          }
        // Arcs per radius.
        std::vector<int> a_slot(n_r), a_up(n_r), a_lo(n_r);
        for (unsigned int k = 0; k < n_r; ++k)
          {
            a_slot[k] = geo::addCircleArc(p_minus[k], centre, p_plus[k]);
            a_up[k]   = geo::addCircleArc(p_plus[k], centre, p_pi[k]);
            a_lo[k]   = geo::addCircleArc(p_pi[k], centre, p_minus[k]);
            geo::mesh::setTransfiniteCurve(a_slot[k],
                                           layout.slot_sector_cells + 1);
            geo::mesh::setTransfiniteCurve(a_up[k], layout.half_cells + 1);
            geo::mesh::setTransfiniteCurve(a_lo[k], layout.half_cells + 1);
          }
        std::vector<int> surfaces;
        for (unsigned int k = 0; k + 1 < n_r; ++k)
          {
            const int l_plus  = geo::addLine(p_plus[k], p_plus[k + 1]);
            const int l_minus = geo::addLine(p_minus[k], p_minus[k + 1]);
            const int l_pi    = geo::addLine(p_pi[k], p_pi[k + 1]);
            for (const int line : {l_plus, l_minus, l_pi})
              geo::mesh::setTransfiniteCurve(line, layout.band_cells[k] + 1);

            const std::vector<std::vector<int>> loops = {
              {a_slot[k], l_plus, -a_slot[k + 1], -l_minus},
              {a_up[k], l_pi, -a_up[k + 1], -l_plus},
              {a_lo[k], l_minus, -a_lo[k + 1], -l_pi}};
            for (const auto &loop : loops)
              {
                const int surface =
                  geo::addPlaneSurface({geo::addCurveLoop(loop)});
                geo::mesh::setTransfiniteSurface(surface);
                geo::mesh::setRecombine(2, surface);
                surfaces.push_back(surface);
              }
          }
        return surfaces;
      }

      /// Bounds of the nodes of a surface, in x and in radius.
      struct SurfaceBounds
      {
        double x_min = 1e300, x_max = -1e300, r_min = 1e300, r_max = -1e300;
      };

      SurfaceBounds
      surface_bounds(const int surface)
      {
        std::vector<std::size_t> tags;
        std::vector<double>      coordinates, parametric;
        gmsh::model::mesh::getNodes(
          tags, coordinates, parametric, 2, surface, true, false);
        SurfaceBounds bounds;
        for (std::size_t i = 0; i + 2 < coordinates.size(); i += 3)
          {
            const double r = std::hypot(coordinates[i + 1], coordinates[i + 2]);
            bounds.x_min   = std::min(bounds.x_min, coordinates[i]);
            bounds.x_max   = std::max(bounds.x_max, coordinates[i]);
            bounds.r_min   = std::min(bounds.r_min, r);
            bounds.r_max   = std::max(bounds.r_max, r);
          }
        return bounds;
      }

      dealii::types::boundary_id
      classify_boundary_surface(const SurfaceBounds      &b,
                                const GeometryParameters &g)
      {
        const double tolerance = 1e-9 * g.outer_diameter;
        if (b.x_max < tolerance)
          return BoundaryIds::ignition_end;
        if (b.x_min > g.tube_length - tolerance)
          return BoundaryIds::far_end;
        if (b.r_max < g.inner_radius() + tolerance)
          return BoundaryIds::inner_surface;
        if (b.r_min > g.outer_radius() - tolerance)
          return BoundaryIds::outer_surface;
        return BoundaryIds::notch;
      }
    } // namespace



    void
    write_notched_tube_mesh(const GeometryParameters &geometry,
                            const std::string        &msh_file)
    {
      geometry.validate();
      GmshSession session;

      const CrossSectionLayout layout   = cross_section_layout(geometry);
      const auto               segments = axial_segments(geometry);

      std::vector<int> section = build_cross_section(layout);
      std::vector<int> volumes;
      int              slot_volume_to_remove = -1;
      for (unsigned int s = 0; s < segments.size(); ++s)
        {
          gmsh::vectorpair sources, extruded;
          for (const int surface : section)
            sources.emplace_back(2, surface);
          const std::vector<int> layers(segments[s].heights.size(), 1);
          geo::extrude(sources,
                       segments[s].length,
                       0,
                       0,
                       extruded,
                       layers,
                       segments[s].heights,
                       true);
          // gmsh returns, per source surface, the top surface, the volume and
          // the four lateral surfaces.
          if (extruded.size() != 6 * section.size())
            throw std::runtime_error(
              "gmsh: unexpected result of the extrusion");
          for (unsigned int i = 0; i < section.size(); ++i)
            {
              section[i] = extruded[6 * i].second;
              volumes.push_back(extruded[6 * i + 1].second);
            }
          // The notch segment (the middle one) loses its slot block.
          if (geometry.has_notch() && s == 1)
            slot_volume_to_remove =
              volumes[volumes.size() - section.size() + 3 * layout.notch_band];
        }
      if (slot_volume_to_remove > 0)
        {
          geo::remove({{3, slot_volume_to_remove}});
          volumes.erase(
            std::find(volumes.begin(), volumes.end(), slot_volume_to_remove));
        }
      geo::synchronize();

      // Surfaces that bound no volume any more (the slot opening) go too.
      gmsh::vectorpair surfaces;
      gmsh::model::getEntities(surfaces, 2);
      std::vector<int> boundary_surfaces;
      for (const auto &surface : surfaces)
        {
          std::vector<int> up, down;
          gmsh::model::getAdjacencies(2, surface.second, up, down);
          if (up.empty())
            gmsh::model::removeEntities({surface});
          else if (up.size() == 1)
            boundary_surfaces.push_back(surface.second);
        }

      gmsh::model::mesh::generate(3);

      std::map<dealii::types::boundary_id, std::vector<int>> groups;
      for (const int surface : boundary_surfaces)
        groups[classify_boundary_surface(surface_bounds(surface), geometry)]
          .push_back(surface);
      for (const auto &group : groups)
        {
          gmsh::model::addPhysicalGroup(2, group.second, group.first);
          gmsh::model::setPhysicalName(2,
                                       group.first,
                                       BoundaryIds::name(group.first));
        }
      gmsh::model::addPhysicalGroup(3, volumes, tube_material_id);
      gmsh::model::setPhysicalName(3, tube_material_id, "tube");

      gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
      gmsh::option::setNumber("Mesh.Binary", 1);
      gmsh::write(msh_file);
    }
  } // namespace Geometry
} // namespace meshfrac
