#ifndef meshfrac_efg_shape_table_h
#define meshfrac_efg_shape_table_h

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/numerics/rtree.h>
#include <meshfrac/efg/conditioning_report.h>
#include <meshfrac/efg/mls.h>
#include <meshfrac/efg/neighbour_search.h>
#include <meshfrac/efg/visibility.h>
#include <vector>

namespace meshfrac
{
  namespace EFG
  {
    /**
     * Precomputed MLS shape data at a set of evaluation points (total
     * Lagrangian: computed once in the reference configuration). The points
     * come in groups - one group per locally owned background cell
     * (reinit_cells()), per boundary face of an owned cell
     * (reinit_boundary_faces()), or per single point (reinit_points()).
     *
     * Storage is flat CSR, in group order (which is the cell order):
     * - per group: its points [group_point_start[g], group_point_start[g+1])
     *   and the sorted union of the local particle indices of its points'
     *   supports;
     * - per point: position, JxW, (faces) normal, MLSStatus, and its entries
     *   [entry_start[q], entry_start[q+1]);
     * - per entry: the index of the particle in the group's union (so that a
     *   solver gathers the group's particle data once), N and Grad N.
     *
     * update() rebuilds only the groups near new obstacles (cracks) and
     * splices them into the live arrays in place: the other groups' data
     * move within the arrays, so a crack increment neither copies the
     * table into new memory nor holds it twice.
     */
    template <int dim>
    class ShapeTable
    {
    public:
      /// Gauss points (order per direction) of the locally owned cells.
      void
      reinit_cells(
        const dealii::parallel::distributed::Triangulation<dim> &tria,
        unsigned int                                             order);

      /// Gauss points with normals on the boundary faces of owned cells.
      void
      reinit_boundary_faces(
        const dealii::parallel::distributed::Triangulation<dim> &tria,
        unsigned int                                             order);

      /**
       * One group per point of @p points, e.g. the particles, with JxW =
       * @p weights (1 if empty).
       */
      void
      reinit_points(const std::vector<dealii::Point<dim>> &points,
                    const std::vector<double>             &weights = {});

      /**
       * Compute the shape data at all points. @p search, and @p visibility
       * if not null, must outlive this object (update() uses them again).
       */
      void
      compute(const NeighbourSearch<dim> &search,
              const Visibility<dim>      *visibility,
              double                      conditioning_threshold);

      /**
       * Recompute the groups with a point whose (enlarged) supports can
       * reach one of @p changed_regions (the bounding boxes of obstacles
       * added to the visibility since the last computation); returns the
       * number of recomputed groups.
       */
      unsigned int
      update(const std::vector<dealii::BoundingBox<dim>> &changed_regions);

      /**
       * Move the entries of the @p n_nearest particles nearest to each point
       * (ties by position, which does not depend on the partition) to the front
       * of the point's entries; both parts keep their order. The functions do
       * not change; compute() and update() restore the search order.
       */
      void
      put_nearest_entries_first(unsigned int n_nearest);

      /// Number of groups.
      unsigned int
      n_groups() const
      {
        return group_point_start.size() - 1;
      }

      /// Number of evaluation points (of all groups).
      unsigned int
      n_points() const
      {
        return points.size();
      }

      /// Number of (point, particle) entries.
      std::size_t
      n_entries() const
      {
        return values.size();
      }

      /// Group of a key (active cell index, times 2 dim plus face number
      /// for faces, point index for points); invalid if not present.
      unsigned int
      group(const unsigned int key) const
      {
        return key < key_to_group.size() ?
                 key_to_group[key] :
                 dealii::numbers::invalid_unsigned_int;
      }

      /// Bytes of the shape data and geometry per evaluation point.
      double
      bytes_per_point() const;

      /// This rank's conditioning diagnostic (use reduce() for all ranks).
      const ConditioningReport<dim> &
      conditioning() const
      {
        return report;
      }

      /// @name Raw CSR arrays, read by EFGValues
      /** @{ */
      /// Group g has the points [group_point_start[g], group_point_start[g+1]);
      /// n_groups() + 1 entries.
      std::vector<unsigned int>           group_point_start;
      /// Group g has the particles group_particles[i], i in
      /// [group_particle_start[g], group_particle_start[g+1]).
      std::vector<unsigned int>           group_particle_start;
      /// Per group: the sorted union of the local particle indices of its
      /// points' supports.
      std::vector<unsigned int>           group_particles;
      /// Position of each point.
      std::vector<dealii::Point<dim>>     points;
      /// Quadrature weight times Jacobian determinant of each point (the given
      /// weight for reinit_points()).
      std::vector<double>                 JxW;
      /// Outward unit normal of each point (boundary faces only; empty
      /// otherwise).
      std::vector<dealii::Tensor<1, dim>> normals;
      /// Which shape functions each point has (MLS or a fallback).
      std::vector<MLSStatus>              status;
      /// Reciprocal condition number estimate of each point's last MLS moment
      /// matrix (of the enlarged supports if the regular ones failed; 0 if
      /// it had too few particles or was not positive definite).
      std::vector<double>                 rcond;
      /// Point q has the entries [entry_start[q], entry_start[q+1]).
      std::vector<unsigned int>           entry_start;
      /// Per entry: the index of its particle in its group's group_particles.
      std::vector<unsigned int>           entry_local;
      /// Per entry: the shape function value N.
      std::vector<double>                 values;
      /// Per entry: the shape function gradient Grad N.
      std::vector<dealii::Tensor<1, dim>> gradients;
      /** @} */

    private:
      /// Compute the groups flagged in @p recompute, keep the others.
      void
      rebuild(const std::vector<bool> &recompute);

      /// Put the spare arrays' groups into the live arrays at the groups
      /// flagged in @p replaced, moving the others in place.
      void
      splice(const std::vector<bool> &replaced);

      /// Recount the report from status and rcond.
      void
      count();

      /// Empty geometry for @p n_keys group keys.
      void
      clear_geometry(unsigned int n_keys);

      /// Append the points of an FEValues or FEFaceValues as group @p key.
      template <typename FEValuesType>
      void
      add_group(unsigned int key, const FEValuesType &fe_values);

      /// Close the geometry: group boxes for update().
      void
      finish_geometry();

      /**
       * What rebuild() computes for the recomputed groups, in group order,
       * before splice() puts it into the live arrays: the per-entry arrays
       * and group particles as in the table, and the counts from which
       * splice() derives the starts. Kept between crack increments (they
       * hold a few groups), so that an increment allocates nothing.
       */
      struct SpareArrays
      {
        /// The particle count of each recomputed group.
        std::vector<unsigned int> group_particle_counts;
        std::vector<unsigned int> group_particles;
        /// The entry count of each point of the recomputed groups.
        std::vector<unsigned int>           point_entry_counts;
        std::vector<unsigned int>           entry_local;
        std::vector<double>                 values;
        std::vector<dealii::Tensor<1, dim>> gradients;
      } spare;

      std::vector<unsigned int>   key_to_group;
      const NeighbourSearch<dim> *search     = nullptr;
      const Visibility<dim>      *visibility = nullptr;
      double                      threshold  = 0;
      ConditioningReport<dim>     report;
      dealii::RTree<std::pair<dealii::BoundingBox<dim>, unsigned int>>
        group_tree;
    };
  } // namespace EFG
} // namespace meshfrac

#endif
