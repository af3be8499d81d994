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
      double upstream = 0;
      /// How far they reach beyond it towards the far end [m] (>= 0).
      double downstream = 0;
      /// Angular range covered by the failed points [degrees].
      double angle_degrees = 0;
      /// The fraction (0 to 1) of the circumference about the axis that
      /// the facets cut: the union of wall_angular_intervals() over the
      /// facets.
      double circumferential_extent = 0;
      /// When the facets that set the axial reach failed (of the facet
      /// farthest towards x = 0 and of the one farthest towards the far
      /// end) [s].
      double upstream_time = 0, downstream_time = 0;

      /**
       * The statistics of @p facets measured from the axial interval
       * [@p start, @p end] (the notch; a point for no notch) in the wall
       * @p inner_radius <= r <= @p outer_radius.
       */
      static CrackStatistics
      measure(const std::vector<CrackFacet> &facets,
              double                         start,
              double                         end,
              double                         inner_radius,
              double                         outer_radius);

      /**
       * The larger speed of the two crack fronts (the axial reach upstream
       * and downstream) between the statistics @p before and @p after,
       * each over the time between the failures of the facets that set
       * the reach then and now (not over the time between the two
       * measurements, which would count a facet that fails just after a
       * measurement as grown in the next interval) [m/s]; 0 if neither
       * front advanced.
       */
      static double
      front_speed(const CrackStatistics &before, const CrackStatistics &after);
    };



    /**
     * The angles about the tube's axis x (from +y towards +z) at which
     * @p facet cuts the wall inner_radius <= r <= outer_radius, as
     * intervals (a, s) from a over a span s [rad]. Exact for the polygon:
     * only the cross-section coordinates (y, z) decide whether a point of
     * the facet lies in the wall, so the intervals are those of the
     * facet's projection on the (y, z) plane (a convex polygon) within the
     * annulus; they can change only at the corners' angles and where an
     * edge meets one of the two circles, and between two such angles the
     * ray at the middle angle decides. A facet whose projection has no
     * area (an axial crack's, in a plane through the axis) cuts no angle;
     * a facet reaching across the bore (the notch's) cuts only where it
     * passes through the wall.
     */
    std::vector<std::pair<double, double>>
    wall_angular_intervals(const CrackFacet &facet,
                           double            inner_radius,
                           double            outer_radius);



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
