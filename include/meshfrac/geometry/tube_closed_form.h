#ifndef meshfrac_geometry_tube_closed_form_h
#define meshfrac_geometry_tube_closed_form_h

#include <deal.II/base/types.h>
#include <map>
#include <meshfrac/geometry/geometry_parameters.h>

namespace meshfrac
{
  namespace Geometry
  {
    /**
     * Area of the slot's cross-section: the part of the annulus
     * r_o - depth <= r <= r_o between the planes z = -width/2 and z = width/2.
     */
    double
    slot_cross_section_area(const GeometryParameters &geometry);

    /**
     * Exact volume of the notched tube: annulus times length minus the slot.
     */
    double
    exact_material_volume(const GeometryParameters &geometry);

    /**
     * Exact area of each boundary of the notched tube (keys: BoundaryIds).
     */
    std::map<dealii::types::boundary_id, double>
    exact_boundary_areas(const GeometryParameters &geometry);
  } // namespace Geometry
} // namespace meshfrac

#endif
