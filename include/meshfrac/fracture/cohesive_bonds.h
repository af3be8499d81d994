#ifndef meshfrac_fracture_cohesive_bonds_h
#define meshfrac_fracture_cohesive_bonds_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <functional>
#include <meshfrac/core/archive.h>
#include <meshfrac/fracture/bond_network.h>
#include <vector>

namespace meshfrac
{
  namespace Fracture
  {
    /**
     * Cohesive forces across cracks: a fracture energy G_c for the bond
     * breaking of FractureModel. Each bond a crack breaks stands for a part
     * a of the crack area and makes the angle with cosine c with the
     * crack's normal (FractureModel computes both from the bond density
     * across the crack's plane, so that the a c of the bonds across a unit
     * area sum to one). A broken bond then pulls its two particles together
     * with a central force a t(delta) along their current segment, by the
     * extrinsic linear softening law
     *
     *   t = sigma_c (1 - delta_max / delta_c) min(delta / delta_max, 1),
     *   delta_c = 2 G_c / sigma_c,
     *
     * of the opening delta = s / c that the bond's stretch s since it broke
     * stands for (a normal opening w stretches the bond by about c w);
     * delta_max is the largest opening so far; unloading towards the
     * origin, no force in compression. In mode I the bonds across a unit
     * area then carry the normal traction t(w), and all of them are spent
     * at w = delta_c, when each has dissipated a c G_c: G_c per unit area.
     * The force is the work-conjugate of the stretch, so the integrator's
     * internal work includes the cohesive work and the energy balance
     * holds.
     *
     * Storage follows BondNetwork: a bond between two owned particles, or
     * two ranks' particles, is stored once from each end, and each end
     * gets its force from its own record (with the same share): the same
     * forces on any number of ranks. The particle position is X_I + u_I,
     * with u_I the displacement coefficient of particle I.
     */
    class CohesiveBonds
    {
    public:
      /// The current position of local particle i (owned or ghost).
      using Positions = std::function<dealii::Point<3>(unsigned int)>;

      /// The law for critical stress @p critical_stress [Pa] and fracture
      /// energy @p fracture_energy [J/m^2] (positive).
      CohesiveBonds(double critical_stress, double fracture_energy);

      /// The crack area a bond stands for [m^2] and the cosine of its angle
      /// with the crack's normal.
      struct Share
      {
        /** @var cosine
         * The cosine of the bond's angle with the crack's normal. */
        /// The crack area the bond stands for [m^2].
        double area, cosine;
      };

      /**
       * Give the bonds @p bonds, broken now, their cohesive force: bond k
       * has the share @p shares[k] (cosine floored at min_cosine); their
       * lengths now (from @p positions) are those of zero stretch.
       */
      void
      add(const std::vector<BondNetwork::BrokenBond> &bonds,
          const std::vector<Share>                   &shares,
          const Positions                            &positions);

      /// The smallest cosine a bond is given: a bond nearly in the crack's
      /// plane is spent at a tenth of delta_c of stretch.
      static constexpr double min_cosine = 0.1;

      /**
       * Add the internal force of the cohesive bonds at the current
       * @p positions to @p force (one entry per owned particle), and update
       * their largest openings; spent bonds are dropped. Call once per
       * step.
       */
      void
      add_forces(const Positions                   &positions,
                 std::vector<dealii::Tensor<1, 3>> &force);

      /// The energy dissipated so far on all ranks [J]. Collective.
      double
      dissipated_energy(MPI_Comm comm) const;

      /**
       * The recoverable energy of the bonds at the particle positions
       * @p positions on all ranks [J]: a bond at opening delta > 0 on its
       * unloading line holds a c t(delta) delta / 2. Collective.
       */
      double
      stored_energy(const Positions &positions, MPI_Comm comm) const;

      /// Number of cohesive bonds not yet spent on all ranks (counted
      /// once). Collective.
      std::uint64_t
      n_bonds(MPI_Comm comm) const;

      /// The (owned, partner) particles of the bonds not yet spent: their
      /// cohesive force still holds the two together.
      std::vector<std::pair<unsigned int, unsigned int>>
      holding_pairs() const;

      /// The opening at which the traction is zero [m].
      double
      critical_opening() const
      {
        return delta_c;
      }

      /// Write or read the state (a checkpoint).
      void
      serialize(Archive &archive);

    private:
      /// The traction t of the law at @p opening on the unloading line of
      /// the largest opening @p max_opening (> 0) [Pa].
      double
      traction(double opening, double max_opening) const;

      struct Bond
      {
        unsigned int owned, partner;
        bool         counted;
        double       area, cosine, length, max_opening;
      };

      const double      sigma_c, fracture_energy, delta_c;
      std::vector<Bond> bonds;
      /// The energy of the spent bonds counted on this rank [J].
      double spent_energy = 0;
    };
  } // namespace Fracture
} // namespace meshfrac

#endif
