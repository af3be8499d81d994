#ifndef meshfrac_tests_tube_mesh_tools_h
#define meshfrac_tests_tube_mesh_tools_h

// Helpers of the tests on the gmsh tube: the thick wall of issue 18 and
// meshing a tube into a distributed triangulation.

#include <deal.II/distributed/tria.h>
#include <meshfrac/core/mpi_tools.h>
#include <meshfrac/geometry/background_mesh.h>
#include <meshfrac/geometry/geometry_parameters.h>
#include <meshfrac/geometry/notched_tube_mesher.h>

namespace meshfrac_test
{
  /**
   * The thick wall of issue 18, without notch, @p length long: OD 41.3 mm,
   * a 6 mm wall with 2 cells through it (3 mm), 111 cells around (1.17 mm
   * at the outer surface, 0.83 mm at the inner) and 1 mm cells along:
   * aspect ratio 2.6 .. 3.6.
   */
  inline meshfrac::Geometry::GeometryParameters
  thick_wall_geometry(const double length)
  {
    meshfrac::Geometry::GeometryParameters geometry;
    geometry.outer_diameter          = 0.0413;
    geometry.wall_thickness          = 0.006;
    geometry.tube_length             = length;
    geometry.notch_length            = 0;
    geometry.cells_through_thickness = 2;
    geometry.cell_size               = 1e-3;
    geometry.far_field_cell_size     = 0;
    return geometry;
  }

  /// Write the gmsh tube of @p geometry (rank 0, tube.msh) and read it
  /// into @p tria. Collective.
  inline void
  mesh_tube(const meshfrac::Geometry::GeometryParameters    &geometry,
            dealii::parallel::distributed::Triangulation<3> &tria)
  {
    meshfrac::run_on_root(tria.get_communicator(), [&]() {
      meshfrac::Geometry::write_notched_tube_mesh(geometry, "tube.msh");
    });
    meshfrac::Geometry::read_background_mesh("tube.msh", tria);
  }
} // namespace meshfrac_test

#endif
