#include <meshfrac/geometry/boundary_ids.h>

namespace meshfrac
{
  namespace Geometry
  {
    namespace BoundaryIds
    {
      std::string
      name(const dealii::types::boundary_id id)
      {
        switch (id)
          {
            case inner_surface:
              return "inner_surface";
            case outer_surface:
              return "outer_surface";
            case notch:
              return "notch";
            case ignition_end:
              return "ignition_end";
            case far_end:
              return "far_end";
            default:
              return "boundary_" + std::to_string(id);
          }
      }
    } // namespace BoundaryIds
  }   // namespace Geometry
} // namespace meshfrac
