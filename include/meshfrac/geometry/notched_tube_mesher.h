#ifndef meshfrac_geometry_notched_tube_mesher_h
#define meshfrac_geometry_notched_tube_mesher_h

#include <meshfrac/geometry/geometry_parameters.h>
#include <string>

namespace meshfrac
{
  namespace Geometry
  {
    /**
     * Build the notched tube with the gmsh C++ API (built-in kernel) and
     * write an all-hexahedral mesh to @p msh_file (gmsh format 4.1).
     *
     * Construction: the cross-section at x = 0 is split into radial bands
     * (with a notch: the ligament r_i..r_o - depth and the notch band
     * r_o - depth..r_o) and three sectors: the slot sector between the
     * planes z = -width/2 and z = +width/2 (so the slot width is exact at
     * every radius), and the two halves of the rest of the annulus. Every
     * patch is a transfinite, recombined (quadrilateral) surface. The
     * cross-section is extruded along x in three segments - up to the notch,
     * along the notch, beyond it - with graded layers (see
     * graded_cell_lengths()); the slot block of the middle segment is then
     * removed, so that the slot's faces are cell faces. The boundary
     * surfaces are classified by position and put into the physical groups
     * of BoundaryIds; the cells into physical group tube_material_id.
     *
     * Call this on one MPI rank only; it opens and closes its own gmsh
     * session. Throws std::runtime_error if gmsh fails.
     */
    void
    write_notched_tube_mesh(const GeometryParameters &geometry,
                            const std::string        &msh_file);
  } // namespace Geometry
} // namespace meshfrac

#endif
