#include <gmsh.h>
#include <meshfrac/geometry/boundary_ids.h>
#include <meshfrac/geometry/mid_surface_mesher.h>
#include <meshfrac/geometry/tube_layout.h>

namespace meshfrac
{
  namespace Geometry
  {
    void
    write_mid_surface_mesh(const GeometryParameters &geometry,
                           const std::string        &msh_file)
    {
      namespace geo = gmsh::model::geo;
      geometry.validate();
      GmshSession session("tube_mid_surface");

      const CrossSectionLayout layout   = mid_surface_layout(geometry);
      const auto               segments = axial_segments(geometry);
      const double             mid_radius =
        0.5 * (geometry.inner_radius() + geometry.outer_radius());

      const TubeCircle circle =
        add_tube_circle(geo::addPoint(0, 0, 0), mid_radius, layout);
      std::vector<int> section = {circle.slot, circle.upper, circle.lower};
      const std::vector<int> ignition_end = section;
      const auto       bodies = extrude_through_segments(1, section, segments);
      std::vector<int> wall, strip;
      for (unsigned int s = 0; s < bodies.size(); ++s)
        for (unsigned int i = 0; i < bodies[s].size(); ++i)
          (geometry.has_notch() && s == 1 && i == 0 ? strip : wall)
            .push_back(bodies[s][i]);
      geo::synchronize();
      gmsh::model::mesh::generate(2);

      gmsh::model::addPhysicalGroup(1, ignition_end, BoundaryIds::ignition_end);
      gmsh::model::setPhysicalName(1,
                                   BoundaryIds::ignition_end,
                                   BoundaryIds::name(
                                     BoundaryIds::ignition_end));
      gmsh::model::addPhysicalGroup(1, section, BoundaryIds::far_end);
      gmsh::model::setPhysicalName(1,
                                   BoundaryIds::far_end,
                                   BoundaryIds::name(BoundaryIds::far_end));
      gmsh::model::addPhysicalGroup(2, wall, MidSurfaceIds::wall);
      gmsh::model::setPhysicalName(2, MidSurfaceIds::wall, "wall");
      if (!strip.empty())
        {
          gmsh::model::addPhysicalGroup(2, strip, MidSurfaceIds::notch_strip);
          gmsh::model::setPhysicalName(2,
                                       MidSurfaceIds::notch_strip,
                                       "notch_strip");
        }
      gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
      gmsh::option::setNumber("Mesh.Binary", 1);
      gmsh::write(msh_file);
    }
  } // namespace Geometry
} // namespace meshfrac
