#ifndef meshfrac_fracture_fracture_model_h
#define meshfrac_fracture_fracture_model_h

#include <deal.II/base/tensor.h>
#include <deal.II/numerics/rtree.h>
#include <meshfrac/efg/shape_table.h>
#include <meshfrac/efg/visibility.h>
#include <meshfrac/fracture/bond_network.h>
#include <meshfrac/fracture/cohesive_bonds.h>
#include <meshfrac/fracture/crack_facet.h>
#include <meshfrac/fracture/crack_tip_propagation.h>
#include <meshfrac/fracture/crackable_body.h>
#include <meshfrac/fracture/fracture_parameters.h>
#include <optional>
#include <vector>

namespace meshfrac
{
  namespace Fracture
  {
    /**
     * Fracture of a CrackableBody (the EFG solid) by the cracking-particle /
     * visibility idea (doc/theory.md section 4). Every Evaluation interval
     * steps, evaluate() checks the criterion at the active points (the
     * quadrature points of the EFG solid: cell Gauss points or, with nodal
     * integration, the particles) of each rank: the max principal
     * value of the smoothed Cauchy stress (CrackableBody::smoothed_stresses(),
     * the stress at the particles as in the paper, interpolated) reaching
     * Critical stress factor x yield stress (or the equivalent plastic
     * strain reaching its critical value), each point's critical value
     * scattered by a deterministic hash of its position if asked. With a Flaw
     * spacing, only flaws start cracks (find_flaws(): one point per cube of
     * that side, with the scattered critical value); the other points fail at
     * the critical value as extensions of a crack or of an initial obstacle. A
     * failed point
     *
     *  - is deactivated (carries no stress from then on; the particles keep
     *    their mass), and
     *  - puts a crack facet through itself: an octagon normal to the max
     *    principal direction of the smoothed stress (mapped to the reference
     * configuration), of radius Facet size factor x the mean support radius
     * there. Facets of neighbouring failed points overlap, so that a
     * propagating crack is one connected surface. If the points are the
     * particles (CrackableBody::points_are_particles()) the first facet of
     * a new crack is moved by r_f / 8 along its normal: a particle on a
     * facet would be visible from both faces and bridge them; the failed
     * particle stays within the band of the shielding below, whose
     * extensions of the crack lie in its plane.
     *
     * Shielding: near a crack tip the max principal stress peaks off the
     * crack's plane (at about +-60 degrees in the LEFM tip field), so a
     * local criterion alone grows a band of parallel cracks. A point within
     * Shielding factor x r_f of a facet centre (r_f its radius) therefore
     * fails only as an extension of the crack of the nearest such facet,
     * within r_f / 4 of its plane (0.6 r_f if the points are the particles:
     * their rows lie half a spacing off a crack between them), and its
     * facet is centred in that plane
     * (connected to the crack) at the projection of the point. The candidates
     * of a step are taken in the order of decreasing criterion over critical
     * value, each shielded by the facets accepted before it. Far from cracks
     * new cracks nucleate freely.
     *
     * With a Fracture energy G_c > 0 the bonds that a step's facets break
     * keep a cohesive force (CohesiveBonds) that softens to zero with their
     * stretch and dissipates G_c per unit of the crack area the facets
     * stand for; with G_c = 0 (the paper) a crack releases its load at once.
     *
     * The new facets of all ranks are gathered on every rank and sorted by
     * position (the same list on any number of ranks), added to the
     * visibility, and then only the affected points are rebuilt: the
     * body's points (CrackableBody::rebuild_near()), attached tables
     * (gauges, output), and the bonds, which break where a facet crosses
     * them.
     *
     * With Propagation = crack tip opening angle and a CrackTipSetup, the
     * criterion above still starts cracks (and breaks a notch's ligament),
     * and besides the tips of the setup's cracks (the notch's ends) grow
     * by the crack-tip opening angle (CrackTipPropagation, every step):
     * each new segment cuts the wall through its thickness
     * (MidSurface::cut()) and is recorded as a facet (centred on the
     * segment, normal to it in the wall, of radius half its length), with
     * the same rebuild.
     */
    class FractureModel
    {
    public:
      /**
       * Fracture of @p body, whose shape tables use @p visibility (both
       * must outlive this object). @p yield_stress scales the critical
       * stress. Builds the bond network. Collective.
       */
      FractureModel(const FractureParameters &parameters,
                    double                    yield_stress,
                    CrackableBody            &body,
                    EFG::Visibility<3>       &visibility,
                    const CrackTipSetup      *crack_tips = nullptr);

      /// The crack-tip model (null unless Propagation = crack tip opening
      /// angle and the body has a CrackTipSetup).
      const CrackTipPropagation *
      crack_tips() const
      {
        return tips ? &*tips : nullptr;
      }

      /// Update @p table (built on the same particles and visibility) too
      /// when cracks grow.
      void
      attach(EFG::ShapeTable<3> &table);

      /**
       * At a step that is a multiple of the evaluation interval: find the
       * failed points, insert their facets and rebuild what they affect, at
       * time @p time. Returns the number of new facets on all ranks.
       * Collective.
       */
      unsigned int
      evaluate(unsigned int step, double time);

      /**
       * Cut @p facets (the same list on every rank, in the reference
       * configuration) into the body as if their points had failed, one
       * after the other, with the same shielding, strips and deactivated
       * points on the facets as grown cracks (a prescribed crack; no point
       * is the failed one, so owned_facets() and the crack output leave
       * these facets out). Returns the number of facets inserted.
       * Collective.
       */
      unsigned int
      cut(const std::vector<CrackFacet> &facets);

      /// The largest values of the criterion's fields now.
      struct Peaks
      {
        /// Max principal Cauchy stress of the quadrature points [Pa].
        double quadrature_stress = 0;
        /// Max principal value of the smoothed stress [Pa].
        double smoothed_stress = 0;
        /// Equivalent plastic strain of the quadrature points.
        double plastic_strain = 0;
      };

      /// The largest values over the active points of all ranks (the
      /// same on every rank). Collective.
      Peaks
      peaks() const;

      /// All crack facets so far (the same on every rank).
      const std::vector<CrackFacet> &
      facets() const
      {
        return all_facets;
      }

      /**
       * The first facet that failed in the run (the first after the
       * initial cuts of the crack-tip model: the notch and the
       * pre-existing cracks), or nullptr if none has.
       */
      const CrackFacet *
      first_failure() const
      {
        return all_facets.size() > n_initial_facets ?
                 &all_facets[n_initial_facets] :
                 nullptr;
      }

      /// The bonds between the particles.
      const BondNetwork &
      bonds() const
      {
        return bond_network;
      }

      /// Number of fragments (count_fragments(); broken bonds whose cohesive
      /// force is not spent still join). Collective.
      unsigned int
      n_fragments() const;

      /**
       * The facets whose failed point is on this rank (each facet belongs to
       * exactly one rank) and u_h at their failed points, for the crack
       * output.
       */
      std::pair<std::vector<CrackFacet>, std::vector<dealii::Tensor<1, 3>>>
      owned_facets() const;

      /// The energy the cohesive forces have dissipated [J] (0 without a
      /// Fracture energy). Collective.
      double
      dissipated_energy() const;

      /// The critical stress [Pa].
      double
      critical_stress() const
      {
        return sigma_c;
      }

      /**
       * Write or read the state of the fracture (a checkpoint): the
       * obstacles of the visibility (the initial ones and every cut), the
       * broken bonds, the cohesive bonds' history, the crack facets and the
       * crack tips. Loading then rebuilds the shape functions of the body
       * and of the attached tables near every cut, as the cuts did; the
       * body's own state (active points, stresses) is the body's to load,
       * after this.
       */
      void
      serialize(Archive &archive);

    private:
      /**
       * Can the criterion be met at an active point of any rank? False if a
       * cheap bound says it cannot (then evaluate() skips the smoothing).
       * Collective.
       */
      bool
      may_meet_criterion() const;

      /**
       * This rank's candidates, the active points where the criterion is
       * met (that can start a crack or extend one): per candidate a record
       * of the criterion over the critical value, the facet (centre, normal
       * from the smoothed stress, radius, tributary area), @p rank, the
       * local point and whether it may start a crack, for the gather of
       * evaluate(). Collective (the smoothed stress).
       */
      std::vector<double>
      candidate_records(unsigned int rank) const;

      /**
       * Is a failure at @p x shielded by an existing crack? The nearest
       * facet within reach (the host) decides which crack @p x would
       * extend; the facets within reach whose centres lie within their
       * radius of the host's plane are that crack's, and @p x must lie in
       * the band of each of their planes. Facets of other (parallel,
       * offset) cracks do not shield. If not shielded and it extends a
       * crack, @p x is moved into the host's plane and @p host is its index
       * (else invalid).
       */
      bool
      shielded(dealii::Point<3> &x, unsigned int &host) const;

      /**
       * The flaws (Flaw spacing > 0): in every cube of the grid of that
       * side, the cell quadrature point (of all ranks) nearest to a hashed
       * position in the cube, ties by position. Sets flaw_scale. Collective.
       */
      void
      find_flaws();

      /**
       * Could a failure at @p x, with a facet of radius @p radius, extend a
       * crack or an initial obstacle? True if a facet centre lies within the
       * shielding reach or an initial obstacle within 2 @p radius (what
       * insert() looks for).
       */
      bool
      could_extend(const dealii::Point<3> &x, double radius) const;

      /**
       * Cut the wall along the crack-tip model's @p segments (the same on
       * every rank) at their times: their triangles into the visibility,
       * their boxes to @p regions, a facet each into facets().
       */
      void
      cut_segments(const std::vector<ThroughCracks::Segment> &segments,
                   std::vector<dealii::BoundingBox<3>>       &regions);

      /**
       * Put @p facet (the same on every rank) into the crack surface unless
       * shielded(): its triangles, and the strip that joins it to the facet
       * it extends, or, for the first facet of a crack, to an initial
       * obstacle (notch, pre-existing crack) within its diameter of its
       * centre (junction_triangles(); a facet within half its radius of a
       * planar obstacle's plane is first moved into that plane); deactivate
       * local point @p failed_point (if valid) and the points on the facet.
       * @p at_failed_point: the facet is centred at a failed point (of any
       * rank); the first facet of a crack through a particle
       * (CrackableBody::points_are_particles()) is moved off it by r_f / 8
       * along its normal. Appends the box of the new triangles to
       * @p regions.
       */
      void
      insert(CrackFacet                           facet,
             bool                                 at_failed_point,
             unsigned int                         failed_point,
             bool                                 may_nucleate,
             std::vector<dealii::BoundingBox<3>> &regions);

      /// Rebuild what the facets in @p regions affect: the shape tables
      /// (the body's and attached) and the bonds; with @p cohesive (and a
      /// Fracture energy) the bonds broken now, by the facets from
      /// @p first_new_facet on, get a cohesive force.
      void
      rebuild(const std::vector<dealii::BoundingBox<3>> &regions,
              unsigned int                               first_new_facet,
              bool                                       cohesive);

      /**
       * The share of the crack of each of the bonds @p broken (this rank's
       * records of the bonds just broken): the area it stands for, the mean
       * of V / S(n) of its two ends (BondNetwork::crossing_moment(); V the
       * particle volume), and the cosine of its angle with n, the normal of
       * the facet from @p first_new_facet on nearest to the bond's
       * midpoint. A bond's two records (on one or two ranks) get the same
       * share. Collective.
       */
      std::vector<CohesiveBonds::Share>
      cohesive_shares(const std::vector<BondNetwork::BrokenBond> &broken,
                      unsigned int first_new_facet) const;

      /// The current position X_I + u_I of local particle @p i.
      dealii::Point<3>
      particle_position(unsigned int i) const;

      /**
       * Deactivate the active local points on @p facet: inside its disc and
       * within the band of its plane in which shielded points may fail.
       * Such points lie on the crack surface; their supports are not cut
       * (a segment that starts on the facet does not cross it), so they
       * would hold the faces together.
       */
      void
      deactivate_points_on(const CrackFacet &facet);

      /**
       * How far local point @p q is along the criterion: its value over the
       * critical value (scattered if asked; failure at 1), the larger of
       * the two for Criterion = stress or plastic strain. The stress part
       * reads @p principal_stress, the max principal stress (or a bound on
       * it) that the criterion reads at the point. With flaws, the larger of
       * the ratio to the critical value (growth) and, at a flaw, to its
       * scattered value; @p may_nucleate tells whether the point has
       * reached its value as a flaw (without flaws: whenever it fails).
       */
      double
      criterion_ratio(unsigned int q,
                      double       principal_stress,
                      bool        &may_nucleate) const;

      const FractureParameters parameters;
      const double             sigma_c;
      /// Criterion stress = quadrature point (else smoothed).
      const bool at_quadrature_points;
      /// The criterion reads the stress, the plastic strain (both for
      /// Criterion = stress or plastic strain).
      const bool reads_stress, reads_plastic_strain;
      /// Per local point 1 + s xi, the factor of Critical value scatter on
      /// its critical values (empty without scatter).
      std::vector<double> critical_scale;
      /// With flaws, per local point 1 + s xi at a flaw, else 0 (empty
      /// without flaws).
      std::vector<double> flaw_scale;
      CrackableBody      &body;
      EFG::Visibility<3> &visibility;
      /// The obstacles before any facet (notch, pre-existing cracks).
      const unsigned int                n_initial_obstacles;
      std::vector<EFG::ShapeTable<3> *> attached;
      BondNetwork                       bond_network;
      /// The cohesive forces of broken bonds (with a Fracture energy).
      std::optional<CohesiveBonds> cohesion;
      std::vector<double>          particle_masses;
      /// The density the lumped masses imply: their sum over the volume
      /// (a particle's volume is its mass over it) [kg/m^3].
      double                  density = 0;
      std::vector<CrackFacet> all_facets;
      /// The facets cut at set-up (the initial cuts of the crack tips).
      unsigned int n_initial_facets = 0;
      /// The facet centres, for shielded().
      dealii::RTree<std::pair<dealii::Point<3>, unsigned int>> facet_tree;
      /// The local points (reference positions), for deactivate_points_on().
      dealii::RTree<std::pair<dealii::Point<3>, unsigned int>> point_tree;
      double max_facet_radius = 0;
      /// For every facet: its failed point on this rank, or invalid.
      std::vector<unsigned int> local_point_of_facet;
      /// The crack-tip model, and which facets are its segments.
      std::optional<CrackTipPropagation> tips;
      std::vector<bool>                  is_segment;
    };
  } // namespace Fracture
} // namespace meshfrac

#endif
