// What the crack statistics of the tube runs measure from crack facets
// (doc/fracture.md, "Crack statistics"; doc/verification.md):
//
// 1. The circumferential extent: the angles at which facets cut the wall
//    R_i <= r <= R_o (wall_angular_intervals(), exact for the polygons),
//    against an independent brute-force measure, the 0.01 degree bins hit by
//    a dense sampling of the facets (2.5 um apart on a 1 mm facet; each
//    end of an interval is then uncertain by one bin, 2.8e-5 of the
//    circumference): a circumferential crack over 260 degrees, one across
//    the notch line (-30 to 30 degrees, the interval that wraps), both also
//    within the closed-form half-widths of their end facets, six separate
//    inclined facets of several sizes and normals, and the notch facet
//    tilted by 1 degree (its projection is a segment off the axis, which
//    still cuts a small angle). Exact cases: the notch's own facet (25.4 mm
//    radius, in the plane through the axis, reaching across the bore) cuts no
//    angle - the corner-based measure it replaces gave the 2 inch runs 0.508 -
//    and a facet across the whole cross-section cuts all of it.
// 2. The speed of a crack front: facets 3 mm apart failing every 1.5 us
//    (2000 m/s), measured at rows 1 us apart, give 2000 m/s to round-off;
//    the reach over the row interval gives 3000 m/s (one facet in a row).

#include "tests.h"

#include <algorithm>
#include <cmath>
#include <meshfrac/fracture/crack_statistics.h>

using namespace meshfrac::Fracture;
using dealii::Point;
using dealii::Tensor;

namespace
{
  const double inner_radius = 0.0197, outer_radius = inner_radius + 0.00089,
               mid_radius = 0.5 * (inner_radius + outer_radius);
  const double degree     = M_PI / 180;

  CrackFacet
  facet(const double        x,
        const double        angle,
        const double        radius,
        const Tensor<1, 3> &normal,
        const double        r    = mid_radius,
        const double        time = 0)
  {
    CrackFacet f;
    f.centre = Point<3>(x, r * std::cos(angle), r * std::sin(angle));
    f.normal = normal / normal.norm();
    f.radius = radius;
    f.time   = time;
    return f;
  }

  Tensor<1, 3>
  vector(const double x, const double y, const double z)
  {
    Tensor<1, 3> v;
    v[0] = x;
    v[1] = y;
    v[2] = z;
    return v;
  }

  /// The fraction of 0.01 degree bins in which samples of @p facets lie in
  /// the wall (samples at most 2.5 um apart on facets up to 3 mm, about 6 um
  /// on larger ones; an angle of 2.5 um at the wall is 0.007 degrees).
  double
  brute_force_extent(const std::vector<CrackFacet> &facets)
  {
    constexpr unsigned int bins = 36000;
    std::vector<char>      hit(bins, 0);
    for (const CrackFacet &f : facets)
      {
        const unsigned int n = std::min(
          4000u, std::max(400u, static_cast<unsigned int>(f.radius / 1.25e-6)));
        for (const auto &triangle : f.triangles())
          for (unsigned int i = 0; i <= n; ++i)
            for (unsigned int j = 0; i + j <= n; ++j)
              {
                const Point<3> p =
                  triangle[0] + (double(i) / n) * (triangle[1] - triangle[0]) +
                  (double(j) / n) * (triangle[2] - triangle[0]);
                const double r = std::hypot(p[1], p[2]);
                if (r < inner_radius || r > outer_radius)
                  continue;
                const double angle =
                  std::fmod(std::atan2(p[2], p[1]) + 2 * M_PI, 2 * M_PI);
                hit[std::min(bins - 1,
                             static_cast<unsigned int>(angle / (2 * M_PI) *
                                                       bins))] = 1;
              }
      }
    return double(std::count(hit.begin(), hit.end(), 1)) / bins;
  }

  double
  extent(const std::vector<CrackFacet> &facets)
  {
    return CrackStatistics::measure(
             facets, 0.4, 0.5, inner_radius, outer_radius)
      .circumferential_extent;
  }
} // namespace

int
main()
{
  meshfrac_test::Log log;

  // 1. Extents against the brute-force measure.
  const Tensor<1, 3>      axial = vector(1, 0, 0);
  std::vector<CrackFacet> ring, notch_line, inclined;
  for (int a = 0; a <= 260; a += 5)
    ring.push_back(facet(0.45, a * degree, 1e-3, axial));
  for (int a = -30; a <= 30; a += 5)
    notch_line.push_back(facet(0.45, a * degree, 1e-3, axial));
  for (unsigned int k = 0; k < 6; ++k)
    {
      // Normals between the hoop and the axial direction, and tilted out
      // of the wall; radii 0.5 to 3 mm.
      const double angle = (40 + 55 * k) * degree, tilt = 15. * k * degree;
      const Tensor<1, 3> hoop   = vector(0, -std::sin(angle), std::cos(angle));
      const Tensor<1, 3> radial = vector(0, std::cos(angle), std::sin(angle));
      inclined.push_back(
        facet(0.45,
              angle,
              0.5e-3 * (k + 1),
              std::cos(tilt) * hoop + std::sin(tilt) * axial + 0.2 * radial));
    }
  const CrackFacet tilted_notch =
    facet(0.457, 0, 0.0254, vector(0, std::sin(degree), std::cos(degree)));
  const double bin_ends = 2. / 36000;
  for (const auto &[name, facets, ends] :
       std::vector<std::tuple<std::string, std::vector<CrackFacet>, int>>{
         {"ring over 260 deg", ring, 1},
         {"across the notch line", notch_line, 1},
         {"inclined facets", inclined, 6},
         {"tilted notch facet", {tilted_notch}, 1}})
    {
      const double exact = extent(facets), sampled = brute_force_extent(facets);
      log << name << ": extent " << std::setprecision(6) << exact
          << ", sampled " << sampled << "\n";
      log.check(std::abs(exact - sampled) <= ends * bin_ends,
                name + ": the brute-force extent within its bins");
    }
  // Closed-form bounds: a 1 mm octagon (inradius 0.924 mm) at the wall
  // spans 2 asin(r / R) about its centre, R between R_i and R_o.
  const double least = 2 * 0.9239 * std::asin(1e-3 / outer_radius) / degree,
               most  = 2 * std::asin(1e-3 / inner_radius) / degree;
  log.check(extent(ring) > (260 + least) / 360 &&
              extent(ring) < (260 + most) / 360,
            "the ring: 260 deg and the half-widths of its end facets");
  log.check(extent(notch_line) > (60 + least) / 360 &&
              extent(notch_line) < (60 + most) / 360,
            "across the notch line: 60 deg and the end facets");

  const CrackFacet notch = facet(0.457, 0, 0.0254, vector(0, 0, 1));
  log.check(extent({notch}) == 0,
            "the notch facet, in a plane through the axis, cuts no angle");
  std::vector<CrackFacet> axial_crack{notch};
  for (unsigned int k = 0; k < 20; ++k)
    axial_crack.push_back(facet(0.49 + 3e-3 * k, 0, 1.5e-3, vector(0, 0, 1)));
  log.check(extent(axial_crack) == 0,
            "an axial crack from the notch cuts no angle");
  log.check(std::abs(extent({facet(0.45, 0, 0.05, axial, 0)}) - 1) < 1e-12,
            "a facet across the whole section cuts all of it");

  // 2. The speed of a front: from the notch's end, facets 3 mm apart, the
  // first at 10.5 us, then one every 1.5 us; rows every 1 us.
  std::vector<CrackFacet> growing{notch};
  CrackStatistics         before = CrackStatistics::measure(
    growing, 0.4443, 0.4697, inner_radius, outer_radius);
  double speed = 0, per_row = 0;
  for (unsigned int row = 1; row <= 40; ++row)
    {
      const double time = row * 1e-6;
      for (double formed = 10.5e-6 + 1.5e-6 * (growing.size() - 1);
           formed <= time;
           formed = 10.5e-6 + 1.5e-6 * (growing.size() - 1))
        growing.push_back(facet(0.4697 + 3e-3 * growing.size(),
                                0,
                                1.5e-3,
                                vector(0, 0, 1),
                                mid_radius,
                                formed));
      const CrackStatistics now = CrackStatistics::measure(
        growing, 0.4443, 0.4697, inner_radius, outer_radius);
      speed   = std::max(speed, CrackStatistics::front_speed(before, now));
      per_row = std::max(per_row, (now.downstream - before.downstream) / 1e-6);
      before  = now;
    }
  log << "front speed " << speed << " m/s (over the row interval " << per_row
      << " m/s)\n";
  log.check(std::abs(speed - 2000) < 1e-6, "the front speed is 2000 m/s");
  log.check(std::abs(per_row - 3000) < 1e-6,
            "the reach over a row interval counts a facet in one row: "
            "3000 m/s");
  return 0;
}
