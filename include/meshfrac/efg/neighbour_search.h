#ifndef meshfrac_efg_neighbour_search_h
#define meshfrac_efg_neighbour_search_h

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/point.h>
#include <deal.II/numerics/rtree.h>
#include <meshfrac/efg/particle_set.h>
#include <vector>

namespace meshfrac
{
  namespace EFG
  {
    /**
     * Which particles' supports cover a point. The support boxes of all
     * local (owned and ghost) particles are packed into R-trees (deal.II's
     * pack_rtree, boost.geometry): building costs O(N log N), a query
     * O(log N + k). Variable radii (graded meshes) and ellipsoids are handled
     * exactly: a box query is followed by the test |T_I (x - X_I)| < scale
     * r_I (ParticleSet). One
     * tree holds the regular supports, a second the supports enlarged by
     * the fallback factor.
     */
    template <int dim>
    class NeighbourSearch
    {
    public:
      /// Build the trees for @p particles (which must outlive this object).
      NeighbourSearch(const ParticleSet<dim> &particles,
                      double                  fallback_factor);

      /**
       * Local indices (sorted) of the particles whose support, enlarged by
       * the fallback factor if @p enlarged, contains @p x strictly.
       */
      void
      find(const dealii::Point<dim>  &x,
           bool                       enlarged,
           std::vector<unsigned int> &result) const;

      /// The support radius factor of the enlarged supports.
      double
      enlargement() const
      {
        return fallback_factor;
      }

      /// The particles searched.
      const ParticleSet<dim> &
      get_particles() const
      {
        return particles;
      }

    private:
      using Tree =
        dealii::RTree<std::pair<dealii::BoundingBox<dim>, unsigned int>>;

      const ParticleSet<dim> &particles;
      const double            fallback_factor;
      Tree                    regular;
      Tree                    large;
    };
  } // namespace EFG
} // namespace meshfrac

#endif
