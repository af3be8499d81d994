#ifndef meshfrac_geometry_mid_surface_mesher_h
#define meshfrac_geometry_mid_surface_mesher_h

#include <meshfrac/geometry/geometry_parameters.h>
#include <string>

namespace meshfrac
{
  namespace Geometry
  {
    /// Material ids of the mid-surface mesh (gmsh physical surface tags).
    namespace MidSurfaceIds
    {
      /// Shell elements of the full wall thickness.
      constexpr int wall = 1;
      /// The strip under the notch: thickness
      /// GeometryParameters::shell_strip_thickness().
      constexpr int notch_strip = 2;
    } // namespace MidSurfaceIds

    /**
     * Build the tube's mid-surface (radius (r_i + r_o)/2) as an all-quad
     * gmsh mesh for the Reissner-Mindlin shell reference and write it to
     * @p msh_file: the circle of mid_surface_layout() (the solid mesher's
     * cross-section, or a slot sector of one cell for
     * GeometryParameters::ShellNotchStrip::one_cell) extruded along x with
     * the same graded axial segments. The elements of the slot sector along
     * the notch form the strip MidSurfaceIds::notch_strip (its width is
     * GeometryParameters::shell_strip_width(): the chord between the planes
     * z = +-w_s/2); all others are
     * MidSurfaceIds::wall. The end circles are the boundaries
     * BoundaryIds::ignition_end and BoundaryIds::far_end. Call on one rank.
     */
    void
    write_mid_surface_mesh(const GeometryParameters &geometry,
                           const std::string        &msh_file);
  } // namespace Geometry
} // namespace meshfrac

#endif
