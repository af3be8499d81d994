#ifndef meshfrac_geometry_boundary_ids_h
#define meshfrac_geometry_boundary_ids_h

#include <array>
#include <deal.II/base/types.h>
#include <string>

namespace meshfrac
{
  namespace Geometry
  {
    /**
     * Boundary ids of the tube mesh. They are the tags of the gmsh physical
     * groups, so that deal.II's GridIn::read_msh() turns them into the
     * boundary ids of the faces.
     */
    namespace BoundaryIds
    {
      /// The inner surface r = r_i: the detonation pressure acts here.
      constexpr dealii::types::boundary_id inner_surface = 1;
      /// The outer surface r = r_o (without the notch opening).
      constexpr dealii::types::boundary_id outer_surface = 2;
      /// All faces of the machined slot: flanks, bottom and both ends.
      constexpr dealii::types::boundary_id notch = 3;
      /// The tube end x = 0, where the detonation is ignited.
      constexpr dealii::types::boundary_id ignition_end = 4;
      /// The tube end x = Tube length.
      constexpr dealii::types::boundary_id far_end = 5;

      /// All boundary ids in order.
      constexpr std::array<dealii::types::boundary_id, 5> all = {
        {inner_surface, outer_surface, notch, ignition_end, far_end}};

      /// The name of a boundary (the gmsh physical group name).
      std::string
      name(dealii::types::boundary_id id);
    } // namespace BoundaryIds

    /// The gmsh physical group tag (and deal.II material id) of the tube's
    /// cells.
    constexpr int tube_material_id = 1;
  } // namespace Geometry
} // namespace meshfrac

#endif
