#ifndef meshfrac_fracture_bond_network_h
#define meshfrac_fracture_bond_network_h

#include <cstdint>
#include <deal.II/base/bounding_box.h>
#include <deal.II/numerics/rtree.h>
#include <meshfrac/core/archive.h>
#include <meshfrac/efg/neighbour_search.h>
#include <meshfrac/efg/particle_set.h>
#include <meshfrac/efg/visibility.h>
#include <vector>

namespace meshfrac
{
  namespace Fracture
  {
    /**
     * The bonds between particles: every pair I, J of particles within the
     * support of each other, |T_I (X_J - X_I)| < r_I and |T_J (X_I - X_J)| <
     * r_J (doc/theory.md section 4.5; for spheres |X_I - X_J| < min(r_I,
     * r_J)), that see each other
     * (the segment crosses no obstacle of the visibility: the notch's flanks
     * are not bonded). A bond is broken, for good, when a crack facet comes
     * to cross it.
     *
     * Storage: for every locally owned particle the list of its bonds (to
     * owned or ghost particles: a particle J that bonds to an owned I covers
     * X_I with its support, so it is always a ghost of this rank). A bond
     * between two ranks' particles is stored on both; it is counted once, on
     * the rank that owns its particle of lower global index. All decisions
     * are geometric, on the globally replicated facets, so 1 and 2 ranks
     * break the same bonds.
     */
    class BondNetwork
    {
    public:
      /// Find the bonds of the owned particles of @p search's particle set.
      void
      build(const EFG::NeighbourSearch<3> &search,
            const EFG::Visibility<3>      &visibility);

      /// A bond of owned particle @p owned to local particle @p partner.
      struct BrokenBond
      {
        /// Local index of the owned particle.
        unsigned int owned;
        /// Local index of the partner particle (owned or ghost).
        unsigned int partner;
        /// Is it counted on this rank (stored on two ranks, counted once)?
        bool counted;
      };

      /**
       * Break the intact bonds that @p visibility now blocks, among the
       * bonds of particles within reach of @p regions (boxes of new
       * facets). Returns the bonds broken on this rank (a bond between two
       * owned particles twice, once from each end).
       */
      std::vector<BrokenBond>
      break_blocked(const EFG::Visibility<3>                  &visibility,
                    const std::vector<dealii::BoundingBox<3>> &regions);

      /// Number of bonds on all ranks. Collective.
      std::uint64_t
      n_bonds() const;

      /// Number of broken bonds on all ranks. Collective.
      std::uint64_t
      n_broken_bonds() const;

      /// Broken over initial bonds of every owned particle (0 if unbonded).
      std::vector<double>
      damage() const;

      /**
       * S_I(n): half the sum of (xi . n)^2 / |xi| over all initial bonds
       * xi = X_J - X_I of owned particle @p i, n = @p normal. Particles of
       * volume V whose bonds are those of I have (1 / V) |xi . n| bonds xi
       * crossing a unit area of a plane with normal n (each bond once); if
       * each stands for the area a = V / S_I, the cosines |xi . n| / |xi| of
       * the bonds crossing a unit area, weighted by a, sum to one.
       */
      double
      crossing_moment(unsigned int i, const dealii::Tensor<1, 3> &normal) const;

      /// Call @p f(J) for the local index of every intact bond partner of
      /// owned particle @p i.
      template <typename Function>
      void
      for_each_intact_bond(const unsigned int i, const Function &f) const
      {
        for (unsigned int b = bond_start[i]; b < bond_start[i + 1]; ++b)
          if (!broken[b])
            f(partner[b]);
      }

      /// The particle set of build().
      const EFG::ParticleSet<3> &
      get_particles() const
      {
        return *particles;
      }

      /// Write or read the state (a checkpoint).
      void
      serialize(Archive &archive);

    private:
      /// Is bond @p b of owned particle @p i counted on this rank?
      bool
      counted_here(unsigned int i, unsigned int b) const;

      const EFG::ParticleSet<3> *particles  = nullptr;
      std::vector<unsigned int>  bond_start = {0};
      std::vector<unsigned int>  partner;
      std::vector<bool>          broken;
      std::uint64_t              n_broken_local = 0;
      /// The owned particles' positions, for break_blocked().
      dealii::RTree<std::pair<dealii::Point<3>, unsigned int>> owned_tree;
    };
  } // namespace Fracture
} // namespace meshfrac

#endif
