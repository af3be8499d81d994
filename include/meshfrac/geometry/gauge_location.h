#ifndef meshfrac_geometry_gauge_location_h
#define meshfrac_geometry_gauge_location_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <meshfrac/geometry/geometry_parameters.h>

namespace meshfrac
{
  namespace Geometry
  {
    /// A point of the tube's wall and the hoop direction there.
    struct GaugeLocation
    {
      /// The point of the wall [m].
      dealii::Point<3>     point;
      /// The unit hoop direction e_theta there.
      dealii::Tensor<1, 3> hoop_direction;
    };

    /**
     * Where a strain gauge at @p axial_position and @p angle_degrees (from
     * +y, the notch, towards +z) reads: the mid-wall point
     * (x, R_m cos theta, R_m sin theta) - or, if that point lies in the
     * notch slot, the middle of the ligament under it - and the hoop
     * direction e_theta there.
     */
    GaugeLocation
    gauge_location(const GeometryParameters &geometry,
                   double                    axial_position,
                   double                    angle_degrees);
  } // namespace Geometry
} // namespace meshfrac

#endif
