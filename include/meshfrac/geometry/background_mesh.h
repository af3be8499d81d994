#ifndef meshfrac_geometry_background_mesh_h
#define meshfrac_geometry_background_mesh_h

#include <deal.II/base/types.h>
#include <deal.II/distributed/tria.h>
#include <meshfrac/geometry/geometry_parameters.h>
#include <map>
#include <string>

namespace meshfrac
{
  namespace Geometry
  {
    /**
     * Read a gmsh .msh file into @p triangulation (every rank reads the whole
     * coarse mesh; p4est then partitions it). Throws std::runtime_error if a
     * cell is not a hexahedron.
     */
    void
    read_background_mesh(
      const std::string                               &msh_file,
      dealii::parallel::distributed::Triangulation<3> &triangulation);

    /**
     * Refine the cells of @p triangulation near the notch of @p geometry
     * Mesh/Notch refinement levels times: each time the active cells whose
     * centre lies within Mesh/Notch refinement margin of the slot (axially
     * beyond its ends, by arc length beside its flanks, at any radius) are
     * halved in every direction. The new vertices lie on the straight edges
     * and planar faces of the coarse cells, so the slot's flanks and chord
     * bottom stay where they are. Nothing happens without a notch.
     */
    void
    refine_near_notch(
      const GeometryParameters                        &geometry,
      dealii::parallel::distributed::Triangulation<3> &triangulation);

    /**
     * What the background mesh measures, summed over all ranks.
     */
    struct MeshMeasures
    {
      /// Number of active cells.
      dealii::types::global_cell_index n_cells = 0;
      /// Number of hexahedral active cells (equal to n_cells for a valid mesh).
      dealii::types::global_cell_index n_hexahedra = 0;
      /// Sum of JxW over all cells (trilinear mapping, exact Gauss rule).
      double material_volume = 0;
      /// Area of the boundary faces of each boundary id.
      std::map<dealii::types::boundary_id, double> boundary_areas;
      /// Smallest cell diameter [m].
      double min_cell_diameter = 0;
      /// Largest cell diameter [m].
      double max_cell_diameter = 0;
    };

    /**
     * Measure the locally owned cells of @p triangulation with Gauss
     * quadrature on the trilinear (MappingQ1) geometry and sum over the ranks.
     */
    MeshMeasures
    measure_mesh(
      const dealii::parallel::distributed::Triangulation<3> &triangulation);
  } // namespace Geometry
} // namespace meshfrac

#endif
