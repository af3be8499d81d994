#include <algorithm>
#include <cmath>
#include <gmsh.h>
#include <map>
#include <meshfrac/geometry/axial_grading.h>
#include <meshfrac/geometry/boundary_ids.h>
#include <meshfrac/geometry/notched_tube_mesher.h>
#include <meshfrac/geometry/tube_layout.h>
#include <stdexcept>
#include <vector>

namespace meshfrac
{
  namespace Geometry
  {
    namespace
    {
      namespace geo = gmsh::model::geo;

      /**
       * The cross-section at x = 0: points, arcs and lines of the patches.
       * Returns the surface tags, three per band: slot sector, upper half,
       * lower half.
       */
      std::vector<int>
      build_cross_section(const CrossSectionLayout &layout)
      {
        const int               centre = geo::addPoint(0, 0, 0);
        std::vector<TubeCircle> circles;
        for (const double r : layout.radii)
          circles.push_back(add_tube_circle(centre, r, layout));
        const auto       n_r = layout.radii.size();
        std::vector<int> surfaces;
        for (unsigned int k = 0; k + 1 < n_r; ++k)
          {
            const TubeCircle &in = circles[k], &out = circles[k + 1];
            const int         l_plus  = geo::addLine(in.plus, out.plus);
            const int         l_minus = geo::addLine(in.minus, out.minus);
            const int         l_pi    = geo::addLine(in.pi, out.pi);
            for (const int line : {l_plus, l_minus, l_pi})
              geo::mesh::setTransfiniteCurve(line, layout.band_cells[k] + 1);

            const std::vector<std::vector<int>> loops = {
              {in.slot, l_plus, -out.slot, -l_minus},
              {in.upper, l_pi, -out.upper, -l_plus},
              {in.lower, l_minus, -out.lower, -l_pi}};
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
      GmshSession session("notched_tube");

      const CrossSectionLayout layout   = cross_section_layout(geometry);
      const auto               segments = axial_segments(geometry);

      std::vector<int> section = build_cross_section(layout);
      const auto       bodies  = extrude_through_segments(2, section, segments);
      std::vector<int> volumes;
      int              slot_volume_to_remove = -1;
      for (unsigned int s = 0; s < bodies.size(); ++s)
        for (unsigned int i = 0; i < bodies[s].size(); ++i)
          {
            // The notch segment (the middle one) loses its slot block.
            if (geometry.has_notch() && s == 1 &&
                i == 3 * static_cast<unsigned int>(layout.notch_band))
              slot_volume_to_remove = bodies[s][i];
            else
              volumes.push_back(bodies[s][i]);
          }
      if (slot_volume_to_remove > 0)
        geo::remove({{3, slot_volume_to_remove}});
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
      if (geometry.slot_sector == GeometryParameters::SlotSector::notch_only)
        {
          std::vector<std::size_t> tags;
          std::vector<double>      coordinates, parametric;
          gmsh::model::mesh::getNodes(
            tags, coordinates, parametric, -1, -1, true, false);
          for (unsigned int k = 0; k < tags.size(); ++k)
            {
              const auto x = widened_slot_sector(geometry,
                                                 {{coordinates[3 * k],
                                                   coordinates[3 * k + 1],
                                                   coordinates[3 * k + 2]}});
              gmsh::model::mesh::setNode(tags[k], {x[0], x[1], x[2]}, {});
            }
        }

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
