#ifndef meshfrac_fracture_crack_facet_h
#define meshfrac_fracture_crack_facet_h

#include <array>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <vector>

namespace meshfrac
{
  namespace Fracture
  {
    /**
     * A crack facet in the reference configuration: a regular polygon with
     * n_vertices corners (a disc) of circumradius @p radius about @p centre,
     * the failed point, in the plane with unit normal @p normal. The
     * polygon's in-plane orientation depends only on the normal, so the same
     * failure rotated in space gives the rotated facet.
     */
    struct CrackFacet
    {
      /// Number of corners of the polygon.
      static constexpr unsigned int n_vertices = 8;

      /// The centre of the polygon (the failed point) [m].
      dealii::Point<3>     centre;
      /// Unit normal of the facet's plane.
      dealii::Tensor<1, 3> normal;
      /// Circumradius of the polygon [m].
      double               radius = 0;
      /// Time at which the point failed [s].
      double time = 0;
      /// The crack area the failed point stands for: its quadrature volume
      /// to the power 2/3 [m^2] (see CrackStatistics).
      double tributary_area = 0;

      /// The corners, counter-clockwise about the normal.
      std::array<dealii::Point<3>, n_vertices>
      vertices() const;

      /// The polygon as a fan of triangles about the centre.
      std::array<std::array<dealii::Point<3>, 3>, n_vertices>
      triangles() const;
    };

    /**
     * The strip that connects @p facet to the facet @p host of the crack it
     * extends (both in the host's plane): the rectangle from the host's
     * centre to the facet's centre, as wide as the smaller facet's
     * diameter, as two triangles. Without it two discs leave gaps (the
     * discs do not tile a plane), through which particles on both sides of
     * the crack still see each other. Empty if the centres coincide.
     */
    std::vector<std::array<dealii::Point<3>, 3>>
    bridge_triangles(const CrackFacet &host, const CrackFacet &facet);

    /// How far, in facet radii, a junction strip reaches beyond the
    /// obstacle's nearest point into the obstacle (see junction_triangles()).
    constexpr double junction_overlap = 0.25;

    /**
     * The strip that joins @p facet, the first facet of a crack, to the
     * obstacle it starts at (the notch or a pre-existing crack, a
     * visibility obstacle and no facet), whose point nearest to the facet's
     * centre is @p obstacle: the rectangle from the centre to that point and
     * junction_overlap facet radii on into the obstacle (so that the strip
     * and the obstacle overlap instead of meeting along an edge), as wide
     * as the facet's diameter, in the plane spanned by that line and the
     * facet's plane. Empty if the obstacle point lies within 45 degrees of
     * the facet's normal (the obstacle lies across the facet's plane, not
     * ahead of it in the crack surface) or on its centre.
     */
    std::vector<std::array<dealii::Point<3>, 3>>
    junction_triangles(const CrackFacet &facet, const dealii::Point<3> &obstacle);
  } // namespace Fracture
} // namespace meshfrac

#endif
