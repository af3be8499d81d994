#ifndef meshfrac_fracture_crack_statistics_h
#define meshfrac_fracture_crack_statistics_h

#include <meshfrac/fracture/crack_facet.h>
#include <vector>

namespace meshfrac
{
  namespace Fracture
  {
    /**
     * What the crack facets say about the crack, in the tube's frame (axis
     * x from the ignition end, angle from +y, the notch, towards +z).
     */
    struct CrackStatistics
    {
      /// Sum of the tributary areas of the failed points: exact for a crack
      /// one layer of quadrature points thick [m^2].
      double area = 0;
      /// How far the failed points reach beyond the reference interval
      /// (the notch) towards x = 0 [m] (>= 0).
      double upstream   = 0;
      /// How far they reach beyond it towards the far end [m] (>= 0).
      double downstream = 0;
      /// Angular range covered by the failed points [degrees].
      double angle_degrees = 0;
      /// The fraction (0 to 1) of the circumference about the axis that
      /// the facets span: the union of their angular intervals (from their
      /// corners).
      double circumferential_extent = 0;

      /**
       * The statistics of @p facets measured from the axial interval
       * [@p start, @p end] (the notch; a point for no notch).
       */
      static CrackStatistics
      measure(const std::vector<CrackFacet> &facets, double start, double end);
    };



    /**
     * The fraction (0 to 1) of the full circle covered by the union of the
     * angular intervals [a, a + s] of @p intervals, pairs (a, s) with any
     * start angle a and a span 0 <= s <= 2 pi [rad].
     */
    double
    angular_coverage(const std::vector<std::pair<double, double>> &intervals);
  } // namespace Fracture
} // namespace meshfrac

#endif
