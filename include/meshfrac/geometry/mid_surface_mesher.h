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
      /// The strip under the notch: thickness reduced by the notch depth.
      constexpr int notch_strip = 2;
    } // namespace MidSurfaceIds

    /**
     * Build the tube's mid-surface (radius (r_i + r_o)/2) as an all-quad
     * gmsh mesh for the Reissner-Mindlin shell reference and write it to
     * @p msh_file: the circle of the solid mesher's cross-section (the same
     * slot sector and circumferential cells) extruded along x with the same
     * graded axial segments. The elements of the slot sector along the notch
     * form the strip MidSurfaceIds::notch_strip (its width is the notch
     * width: the chord between the flank planes z = +-w/2); all others are
     * MidSurfaceIds::wall. The end circles are the boundaries
     * BoundaryIds::ignition_end and BoundaryIds::far_end. Call on one rank.
     */
    void
    write_mid_surface_mesh(const GeometryParameters &geometry,
                           const std::string        &msh_file);
  } // namespace Geometry
} // namespace meshfrac

#endif
