#ifndef meshfrac_efg_visibility_h
#define meshfrac_efg_visibility_h

#include <array>
#include <deal.II/base/bounding_box.h>
#include <deal.II/base/point.h>
#include <deal.II/numerics/rtree.h>
#include <meshfrac/core/archive.h>
#include <meshfrac/geometry/geometry_parameters.h>
#include <optional>
#include <vector>

namespace meshfrac
{
  namespace EFG
  {
    /**
     * The visibility criterion: a particle is removed from the support of a
     * point when the open segment between them passes through a
     * traction-free obstacle. Two kinds of obstacles:
     *
     * - voids: axis-parallel boxes cut out of the material (the machined
     *   slot of the notch). The segment is blocked if it enters the box
     *   shrunk by a tolerance, so that particles on the void's faces still
     *   see the material on their own side.
     * - facets: triangles (crack facets of the fracture model). The segment
     *   is blocked if it crosses the closed triangle strictly between its
     *   end points.
     *
     * Obstacles are kept in an R-tree, so a query costs O(log n_obstacles);
     * may_block() lets a caller skip all tests for a point whose support
     * box meets no obstacle. Obstacles can be added at any time;
     * ShapeTable::update() then rebuilds only the points near them.
     */
    template <int dim>
    class Visibility
    {
    public:
      /// Add a void box; @p tolerance is by how much it is shrunk.
      void
      add_void(const dealii::BoundingBox<dim> &box, double tolerance);

      /// Add a crack facet (a triangle); returns its bounding box.
      dealii::BoundingBox<dim>
      add_facet(const std::array<dealii::Point<dim>, 3> &triangle);

      /// The bounding boxes of the obstacles from number @p first on (the
      /// regions that they cut).
      std::vector<dealii::BoundingBox<dim>>
      boxes_from(unsigned int first) const
      {
        return std::vector<dealii::BoundingBox<dim>>(boxes.begin() + first,
                                                     boxes.end());
      }

      /// Write or read the obstacles (a checkpoint); loading rebuilds the
      /// R-tree in the order in which they were added.
      void
      serialize(Archive &archive);

      /// Number of obstacles.
      unsigned int
      n_obstacles() const
      {
        return boxes.size();
      }

      /// True if an obstacle's bounding box meets @p box.
      bool
      may_block(const dealii::BoundingBox<dim> &box) const;

      /// True if the open segment @p a -- @p b passes through an obstacle.
      bool
      blocked(const dealii::Point<dim> &a, const dealii::Point<dim> &b) const;

      /// A point of an obstacle, and the unit normal of a facet obstacle
      /// (zero for a void).
      struct ObstaclePoint
      {
        /// The point on the obstacle.
        dealii::Point<dim> point;
        /// The facet's unit normal; zero for a void.
        dealii::Tensor<1, dim> normal;
      };

      /**
       * The point nearest to @p x of the obstacles with an index below
       * @p n_first (the first ones added: the notch and pre-existing cracks
       * before any crack facet; a void counts with its shrunk box), if one
       * lies within @p radius of @p x.
       */
      std::optional<ObstaclePoint>
      nearest_point(const dealii::Point<dim> &x,
                    double                    radius,
                    unsigned int              n_first) const;

    private:
      /// Box (shrunk) of every obstacle, and for facets the triangle.
      std::vector<dealii::BoundingBox<dim>>          boxes;
      std::vector<bool>                              is_facet;
      std::vector<std::array<dealii::Point<dim>, 3>> triangles;
      std::vector<unsigned int>                      triangle_of;
      dealii::RTree<std::pair<dealii::BoundingBox<dim>, unsigned int>> tree;
    };

    /**
     * Add the notch's slot of @p geometry as a void to @p visibility: the box
     * between the flanks z = +-width/2, from the notch bottom (the chord
     * y = sqrt(r_b^2 - width^2/4), as in the mesh) to beyond the outer
     * surface, over the notch length. The shrink tolerance is twice the
     * sagitta of the bottom arc, width^2/(4 r_b), so that bottom particles
     * on the arc still see the ligament. Nothing is added without a notch.
     */
    void
    add_notch_slot(const Geometry::GeometryParameters &geometry,
                   Visibility<3>                      &visibility);
  } // namespace EFG
} // namespace meshfrac

#endif
