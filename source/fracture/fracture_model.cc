#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deal.II/base/mpi.h>
#include <deal.II/base/symmetric_tensor.h>
#include <limits>
#include <map>
#include <meshfrac/fracture/fracture_model.h>
#include <meshfrac/fracture/fragment_count.h>
#include <numeric>
#include <optional>
#include <tuple>

namespace meshfrac
{
  namespace Fracture
  {
    using namespace dealii;
    namespace bgi = boost::geometry::index;

    namespace
    {
      /// SplitMix64 finaliser: a well-mixed 64-bit hash of @p z.
      std::uint64_t
      mix(std::uint64_t z)
      {
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
      }

      /// A number in [0, 1) that depends only on @p key and @p salt.
      double
      unit_hash(const std::array<std::int64_t, 3> &key, const unsigned int salt)
      {
        std::uint64_t h = 0x9e3779b97f4a7c15ULL + salt;
        for (unsigned int d = 0; d < 3; ++d)
          h = mix(h ^ static_cast<std::uint64_t>(key[d]));
        return (h >> 11) * 0x1.0p-53;
      }

      /// A number in [-1, 1) that depends only on @p x (to 1 nm).
      double
      position_hash(const Point<3> &x)
      {
        return 2. * unit_hash({{std::llround(x[0] * 1e9),
                                std::llround(x[1] * 1e9),
                                std::llround(x[2] * 1e9)}},
                              0) -
               1.;
      }

      /// The cube of side @p spacing that contains @p x.
      std::array<std::int64_t, 3>
      cube_of(const Point<3> &x, const double spacing)
      {
        return {{static_cast<std::int64_t>(std::floor(x[0] / spacing)),
                 static_cast<std::int64_t>(std::floor(x[1] / spacing)),
                 static_cast<std::int64_t>(std::floor(x[2] / spacing))}};
      }

      /// Half-width of the band about a facet's plane, in facet radii, in
      /// which a shielded point may still fail (see shielded()): a quarter
      /// of a radius, half the quadrature point spacing for the default
      /// facet size, so that one layer of points cracks.
      constexpr double band_factor = 0.25;

      /// The same band where the points are the particles (nodal
      /// integration): a little more than half the particle spacing for the
      /// default facet size, so that the rows of particles on both sides of
      /// a crack's plane between them (0.5 spacings off) can extend it, and
      /// the next rows (1.5 spacings) cannot. Only for the shielding: the
      /// particles off a facet's plane are not on it (deactivate_points_on()
      /// keeps band_factor).
      constexpr double particle_band_factor = 0.6;

      /// Below this fraction of the critical value in every raw stress the
      /// smoothed stress is not computed (see may_meet_criterion()).
      constexpr double smoothing_margin = 0.8;

      /// An upper bound of the largest principal value of @p sigma without
      /// an eigenvalue solve: sigma_1 <= tr(sigma) / 3 + sqrt(2/3)
      /// |dev(sigma)| (equality for two equal smaller eigenvalues).
      double
      principal_stress_bound(const SymmetricTensor<2, 3> &sigma)
      {
        return trace(sigma) / 3 + std::sqrt(2. / 3.) * deviator(sigma).norm();
      }

      /// Below this criterion ratio of principal_stress_bound() no point
      /// can meet the criterion: 1 less the rounding of the bound and of the
      /// eigenvalue solve (a few ulps; the bound is exact for uniaxial
      /// stress).
      constexpr double bound_ratio_margin = 1 - 1e-10;

      /// Doubles per candidate record of the gather: criterion over
      /// critical value, centre, normal, radius, tributary area, rank, local
      /// point, may it start a crack.
      constexpr unsigned int record_size = 12;

      /// One candidate record.
      using CandidateRecord = std::array<double, record_size>;

      /// The candidate records of all ranks (@p gathered, per rank), the
      /// most overloaded first (ties by position).
      std::vector<CandidateRecord>
      sorted_candidates(const std::vector<std::vector<double>> &gathered)
      {
        std::vector<CandidateRecord> candidates;
        for (const auto &from_rank : gathered)
          for (unsigned int k = 0; k < from_rank.size(); k += record_size)
            {
              CandidateRecord record;
              std::copy(from_rank.begin() + k,
                        from_rank.begin() + k + record_size,
                        record.begin());
              candidates.push_back(record);
            }
        std::sort(candidates.begin(),
                  candidates.end(),
                  [](const auto &a, const auto &b) {
                    if (a[0] != b[0])
                      return a[0] > b[0];
                    return std::lexicographical_compare(a.begin() + 1,
                                                        a.begin() + 4,
                                                        b.begin() + 1,
                                                        b.begin() + 4);
                  });
        return candidates;
      }

      /// The facet of candidate @p record, failed at time @p time.
      CrackFacet
      facet_of(const CandidateRecord &record, const double time)
      {
        CrackFacet facet;
        facet.centre = Point<3>(record[1], record[2], record[3]);
        for (unsigned int d = 0; d < 3; ++d)
          facet.normal[d] = record[4 + d];
        facet.radius         = record[7];
        facet.tributary_area = record[8];
        facet.time           = time;
        return facet;
      }
    } // namespace



    FractureModel::FractureModel(const FractureParameters &parameters,
                                 const double              yield_stress,
                                 CrackableBody            &body,
                                 EFG::Visibility<3>       &visibility,
                                 const CrackTipSetup      *crack_tips)
      : parameters(parameters)
      , sigma_c(parameters.critical_stress(yield_stress))
      , at_quadrature_points(
          parameters.criterion_stress ==
          FractureParameters::CriterionStress::quadrature_point)
      , reads_stress(parameters.uses_stress())
      , reads_plastic_strain(parameters.uses_plastic_strain())
      , body(body)
      , visibility(visibility)
      , n_initial_obstacles(visibility.n_obstacles())
    {
      bond_network.build(body.neighbour_search(), visibility);
      std::vector<std::pair<Point<3>, unsigned int>> points;
      for (unsigned int q = 0; q < body.n_local_points(); ++q)
        points.emplace_back(body.reference_point(q), q);
      point_tree = pack_rtree(points);
      for (unsigned int i = 0; i < body.particles().n_locally_owned(); ++i)
        particle_masses.push_back(body.particle_mass(i));
      // The lumped masses sum to rho V (partition of unity).
      density = Utilities::MPI::sum(std::accumulate(particle_masses.begin(),
                                                    particle_masses.end(),
                                                    0.),
                                    body.particles().get_communicator()) /
                body.material_volume();
      if (parameters.flaw_spacing > 0)
        find_flaws();
      else if (parameters.critical_value_scatter != 0)
        for (unsigned int q = 0; q < body.n_local_points(); ++q)
          critical_scale.push_back(1 +
                                   parameters.critical_value_scatter *
                                     position_hash(body.reference_point(q)));
      if (parameters.fracture_energy > 0)
        {
          cohesion.emplace(sigma_c, parameters.fracture_energy);
          const auto positions = [this](const unsigned int i) {
            return particle_position(i);
          };
          body.add_particle_forces(
            [this, positions](std::vector<Tensor<1, 3>> &force) {
              cohesion->add_forces(positions, force);
            },
            [this, positions]() {
              const MPI_Comm comm = this->body.particles().get_communicator();
              return ParticleForceEnergy{cohesion->stored_energy(positions,
                                                                 comm),
                                         cohesion->dissipated_energy(comm)};
            });
        }
      if (crack_tips &&
          parameters.propagation ==
            FractureParameters::Propagation::crack_tip_opening_angle)
        {
          // Segments of half the mean support radius over all the
          // body's points, unless given.
          double sum = 0;
          for (unsigned int q = 0; q < body.n_local_points(); ++q)
            sum += body.support_radius_at(q);
          const MPI_Comm comm = body.particles().get_communicator();
          const double   mean =
            Utilities::MPI::sum(sum, comm) /
            Utilities::MPI::sum(double(body.n_local_points()), comm);
          tips.emplace(parameters,
                       *crack_tips,
                       parameters.crack_segment_length > 0 ?
                         parameters.crack_segment_length :
                         0.5 * mean);
          std::vector<BoundingBox<3>> regions;
          cut_segments(tips->initial_cuts(), regions);
          n_initial_facets = all_facets.size();
          rebuild(regions, 0, false);
        }
    }



    Point<3>
    FractureModel::particle_position(const unsigned int i) const
    {
      return body.particles().position(i) + body.particle_displacement(i);
    }



    void
    FractureModel::attach(EFG::ShapeTable<3> &table)
    {
      attached.push_back(&table);
    }



    void
    FractureModel::find_flaws()
    {
      // This rank's nearest point to each cube's flaw position: cube,
      // distance, position.
      const double spacing = parameters.flaw_spacing;
      std::map<std::array<std::int64_t, 3>, std::array<double, 4>> nearest;
      const auto keep_nearer = [&](const std::array<std::int64_t, 3> &cube,
                                   const std::array<double, 4> &candidate) {
        const auto it = nearest.find(cube);
        if (it == nearest.end() || candidate < it->second)
          nearest[cube] = candidate;
      };
      for (unsigned int q = 0; q < body.n_local_points(); ++q)
        {
          const Point<3> &x    = body.reference_point(q);
          const auto      cube = cube_of(x, spacing);
          Point<3>        flaw;
          for (unsigned int d = 0; d < 3; ++d)
            flaw[d] = spacing * (cube[d] + unit_hash(cube, 1 + d));
          keep_nearer(cube, {{x.distance(flaw), x[0], x[1], x[2]}});
        }
      std::vector<double> records;
      for (const auto &[cube, candidate] : nearest)
        {
          records.insert(records.end(), cube.begin(), cube.end());
          records.insert(records.end(), candidate.begin(), candidate.end());
        }
      for (const std::vector<double> &from_rank :
           Utilities::MPI::all_gather(body.particles().get_communicator(),
                                      records))
        for (unsigned int r = 0; r < from_rank.size(); r += 7)
          keep_nearer({{std::llround(from_rank[r]),
                        std::llround(from_rank[r + 1]),
                        std::llround(from_rank[r + 2])}},
                      {{from_rank[r + 3],
                        from_rank[r + 4],
                        from_rank[r + 5],
                        from_rank[r + 6]}});
      flaw_scale.assign(body.n_local_points(), 0.);
      for (unsigned int q = 0; q < body.n_local_points(); ++q)
        {
          const Point<3> &x    = body.reference_point(q);
          const auto      cube = cube_of(x, spacing);
          const auto     &best = nearest.at(cube);
          if (best[1] == x[0] && best[2] == x[1] && best[3] == x[2])
            flaw_scale[q] = 1 + parameters.critical_value_scatter *
                                  (2 * unit_hash(cube, 0) - 1);
        }
    }



    bool
    FractureModel::could_extend(const Point<3> &x, const double radius) const
    {
      BoundingBox<3> box(std::make_pair(x, x));
      box.extend(parameters.shielding_factor * max_facet_radius);
      return facet_tree.qbegin(bgi::intersects(box)) != facet_tree.qend() ||
             visibility.nearest_point(x, 2 * radius, n_initial_obstacles)
               .has_value();
    }



    double
    FractureModel::criterion_ratio(const unsigned int q,
                                   const double       principal_stress,
                                   bool              &may_nucleate) const
    {
      double ratio = reads_stress ? principal_stress / sigma_c : 0;
      if (reads_plastic_strain)
        ratio = std::max(ratio,
                         body.equivalent_plastic_strain(q) /
                           parameters.critical_plastic_strain);
      if (!flaw_scale.empty())
        {
          const double as_flaw = flaw_scale[q] > 0 ? ratio / flaw_scale[q] : 0;
          may_nucleate         = as_flaw >= 1;
          return std::max(ratio, as_flaw);
        }
      may_nucleate = true;
      return critical_scale.empty() ? ratio : ratio / critical_scale[q];
    }



    bool
    FractureModel::shielded(Point<3> &x, unsigned int &host) const
    {
      // Within the shielding distance of a facet a failure counts only as an
      // extension of the crack of the nearest facet (the host): close to the
      // planes of that crack's facets within reach, and then its facet is
      // put into the host's plane, so that the crack stays one connected
      // surface and does not drift by a point spacing per step. The facets
      // of that crack are those whose centres lie within their radius of
      // the host's plane. Other cracks do not shield: two parallel cracks
      // offset by less than the reach would otherwise shield each other's
      // planes, and neither could grow.
      const double   reach = parameters.shielding_factor * max_facet_radius;
      BoundingBox<3> box(std::make_pair(x, x));
      box.extend(reach);
      std::vector<unsigned int> within_reach;
      double                    nearest = std::numeric_limits<double>::max();
      host                              = numbers::invalid_unsigned_int;
      for (auto it = facet_tree.qbegin(bgi::intersects(box));
           it != facet_tree.qend();
           ++it)
        {
          const double distance = x.distance(all_facets[it->second].centre);
          if (distance >=
              parameters.shielding_factor * all_facets[it->second].radius)
            continue;
          within_reach.push_back(it->second);
          if (distance < nearest)
            {
              nearest = distance;
              host    = it->second;
            }
        }
      if (host == numbers::invalid_unsigned_int)
        return false;
      const CrackFacet &host_facet = all_facets[host];
      for (const unsigned int f : within_reach)
        {
          const CrackFacet &facet = all_facets[f];
          if (std::abs((facet.centre - host_facet.centre) *
                       host_facet.normal) <= host_facet.radius &&
              std::abs((x - facet.centre) * facet.normal) >
                (body.points_are_particles() ? particle_band_factor :
                                               band_factor) *
                  facet.radius)
            return true;
        }
      x -= ((x - host_facet.centre) * host_facet.normal) * host_facet.normal;
      return false;
    }



    void
    FractureModel::deactivate_points_on(const CrackFacet &facet)
    {
      BoundingBox<3> box(std::make_pair(facet.centre, facet.centre));
      box.extend(facet.radius);
      for (auto it = point_tree.qbegin(bgi::intersects(box));
           it != point_tree.qend();
           ++it)
        {
          const Tensor<1, 3> d      = it->first - facet.centre;
          const double       normal = d * facet.normal;
          if (body.is_active(it->second) &&
              std::abs(normal) <= band_factor * facet.radius &&
              (d - normal * facet.normal).norm() <= facet.radius)
            body.deactivate(it->second);
        }
    }



    bool
    FractureModel::may_meet_criterion() const
    {
      // The crack plane, and by default the stress criterion (doc/theory.md
      // section 4.1: the stress at the particles), use the smoothed stress:
      // at the quadrature points around a crack tip the raw stress has its
      // maximum off the crack's plane and principal directions tilted by the
      // tip field (by up to 60 degrees). With Criterion stress = quadrature
      // point the criterion reads the raw stress. The smoothed stress is
      // (nearly: the MLS functions are almost non-negative) a convex
      // combination of the raw stresses, so its max principal value cannot
      // reach the critical value while every raw one stays below
      // smoothing_margin times it; the raw one cannot while the bound below
      // stays below it; nor can the plastic strain while it stays below its
      // critical value: skip the projection then. This check runs every
      // step, so it uses the cheap upper bound principal_stress_bound()
      // instead of an eigenvalue solve per point.
      double largest = 0;
      for (unsigned int q = 0; q < body.n_local_points(); ++q)
        if (body.is_active(q))
          {
            const double bound =
              reads_stress ? principal_stress_bound(body.cauchy_stress(q)) : 0;
            bool may_nucleate;
            largest =
              std::max(largest, criterion_ratio(q, bound, may_nucleate));
          }
      const bool smoothed_criterion = reads_stress && !at_quadrature_points;
      return Utilities::MPI::max(largest,
                                 body.particles().get_communicator()) >=
             (smoothed_criterion ? smoothing_margin : 1.);
    }



    std::vector<double>
    FractureModel::candidate_records(const unsigned int rank) const
    {
      const std::vector<SymmetricTensor<2, 3>> stress =
        body.smoothed_stresses();
      // Points that fail only as extensions (with flaws) are candidates
      // only near a crack or an initial obstacle: in a uniformly loaded
      // body above the critical value every point would be one, every step.
      std::vector<double> records;
      for (unsigned int q = 0; q < body.n_local_points(); ++q)
        if (body.is_active(q))
          {
            // The criterion ratio grows with the stress: where even the
            // bound of sigma_1 stays below the critical value (most points),
            // sigma_1 does, and the eigenvalue solve is skipped.
            double principal_stress = 0;
            bool   may_nucleate;
            if (reads_stress)
              {
                const SymmetricTensor<2, 3> sigma =
                  at_quadrature_points ? body.cauchy_stress(q) : stress[q];
                if (criterion_ratio(q,
                                    principal_stress_bound(sigma),
                                    may_nucleate) < bound_ratio_margin)
                  continue;
                principal_stress = eigenvalues(sigma)[0];
              }
            const double ratio =
              criterion_ratio(q, principal_stress, may_nucleate);
            const Point<3> &x = body.reference_point(q);
            if (ratio >= 1 &&
                (may_nucleate || could_extend(x,
                                              parameters.facet_size_factor *
                                                body.support_radius_at(q))))
              {
                // The reference normal of the current principal plane:
                // F^T n.
                Tensor<1, 3> normal = transpose(body.deformation_gradient(q)) *
                                      eigenvectors(stress[q])[0].second;
                normal /= normal.norm();
                records.insert(records.end(),
                               {ratio,
                                x[0],
                                x[1],
                                x[2],
                                normal[0],
                                normal[1],
                                normal[2],
                                parameters.facet_size_factor *
                                  body.support_radius_at(q),
                                std::pow(body.point_weight(q), 2. / 3.),
                                double(rank),
                                double(q),
                                double(may_nucleate)});
              }
          }
      return records;
    }



    unsigned int
    FractureModel::evaluate(const unsigned int step, const double time)
    {
      std::vector<BoundingBox<3>> regions;
      const unsigned int          n_before = all_facets.size();
      if (step % parameters.evaluation_interval == 0 && may_meet_criterion())
        {
          const MPI_Comm     comm = body.particles().get_communicator();
          const unsigned int rank = Utilities::MPI::this_mpi_process(comm);
          // Every rank takes the same decisions in the same order, for any
          // partition.
          const std::vector<CandidateRecord> candidates = sorted_candidates(
            Utilities::MPI::all_gather(comm, candidate_records(rank)));
          for (const CandidateRecord &record : candidates)
            if (tips)
              {
                // With crack tips the criterion only starts cracks.
                const CrackFacet facet = facet_of(record, time);
                cut_segments(tips->nucleate(facet.centre, facet.normal, time),
                             regions);
              }
            else
              insert(facet_of(record, time),
                     true,
                     record[9] == rank ? static_cast<unsigned int>(record[10]) :
                                         numbers::invalid_unsigned_int,
                     record[11] != 0,
                     regions);
        }
      if (tips)
        cut_segments(tips->evaluate(body, time), regions);
      rebuild(regions, n_before, true);
      return regions.size();
    }



    void
    FractureModel::cut_segments(
      const std::vector<ThroughCracks::Segment> &segments,
      std::vector<BoundingBox<3>>               &regions)
    {
      const MidSurface &surface   = tips->cracks().surface();
      const double      thickness = surface.thickness();
      for (const ThroughCracks::Segment &segment : segments)
        {
          BoundingBox<3> box(std::make_pair(segment.a, segment.a));
          for (const auto &triangle :
               surface.cut(segment.a, segment.b, thickness))
            box.merge_with(visibility.add_facet(triangle));
          regions.push_back(box);
          CrackFacet         facet;
          const Tensor<1, 3> chord = segment.b - segment.a;
          facet.centre             = surface.project(segment.a + 0.5 * chord);
          facet.normal = cross_product_3d(surface.normal(facet.centre), chord);
          facet.normal /= facet.normal.norm();
          facet.radius         = 0.5 * chord.norm();
          facet.time           = segment.time;
          facet.tributary_area = chord.norm() * thickness;
          all_facets.push_back(facet);
          local_point_of_facet.push_back(numbers::invalid_unsigned_int);
          is_segment.resize(all_facets.size(), false);
          is_segment.back() = true;
        }
    }



    unsigned int
    FractureModel::cut(const std::vector<CrackFacet> &facets)
    {
      std::vector<BoundingBox<3>> regions;
      for (const CrackFacet &facet : facets)
        insert(facet, false, numbers::invalid_unsigned_int, true, regions);
      rebuild(regions, all_facets.size(), false);
      return regions.size();
    }



    void
    FractureModel::insert(CrackFacet                   facet,
                          const bool                   at_failed_point,
                          const unsigned int           failed_point,
                          const bool                   may_nucleate,
                          std::vector<BoundingBox<3>> &regions)
    {
      unsigned int host;
      if (shielded(facet.centre, host))
        return;
      // The first facet of a crack that starts at an initial obstacle: a
      // pre-existing crack is continued in its plane (as an extension
      // continues its host) if the facet lies within half its radius of
      // that plane - the first rows of quadrature points lie off a crack's
      // plane -, and the facet is joined to the obstacle.
      std::optional<EFG::Visibility<3>::ObstaclePoint> obstacle;
      if (host == numbers::invalid_unsigned_int)
        obstacle = visibility.nearest_point(facet.centre,
                                            2 * facet.radius,
                                            n_initial_obstacles);
      // Away from cracks and obstacles only a flaw starts a crack.
      if (host == numbers::invalid_unsigned_int && !obstacle && !may_nucleate)
        return;
      // In the plane of the crack it extends (shielded() moved it there).
      bool in_plane = host != numbers::invalid_unsigned_int;
      if (obstacle)
        {
          const double offset =
            (facet.centre - obstacle->point) * obstacle->normal;
          if (std::abs(offset) <= 0.5 * facet.radius)
            {
              facet.centre -= offset * obstacle->normal;
              in_plane = true;
            }
        }
      // The plane of a new crack through a failed particle (nodal
      // integration) would leave the particle visible from both faces,
      // bridging them: it passes half the shielding band beside it (the
      // particle stays in the band: one layer of points fails).
      if (at_failed_point && !in_plane && body.points_are_particles())
        facet.centre += 0.5 * band_factor * facet.radius * facet.normal;
      BoundingBox<3> box(std::make_pair(facet.centre, facet.centre));
      const auto     add = [&](const auto &triangles) {
        for (const auto &triangle : triangles)
          box.merge_with(visibility.add_facet(triangle));
      };
      add(facet.triangles());
      if (host != numbers::invalid_unsigned_int)
        add(bridge_triangles(all_facets[host], facet));
      else if (obstacle)
        add(junction_triangles(facet, obstacle->point));
      regions.push_back(box);
      facet_tree.insert(std::make_pair(facet.centre, all_facets.size()));
      max_facet_radius = std::max(max_facet_radius, facet.radius);
      all_facets.push_back(facet);
      local_point_of_facet.push_back(failed_point);
      if (failed_point != numbers::invalid_unsigned_int)
        body.deactivate(failed_point);
      deactivate_points_on(facet);
    }



    void
    FractureModel::rebuild(const std::vector<BoundingBox<3>> &regions,
                           const unsigned int                 first_new_facet,
                           const bool                         cohesive)
    {
      if (regions.empty())
        return;
      body.rebuild_near(regions, parameters.conditioning_ratio);
      for (EFG::ShapeTable<3> *table : attached)
        table->update(regions);
      const std::vector<BondNetwork::BrokenBond> broken =
        bond_network.break_blocked(visibility, regions);
      if (cohesion && cohesive)
        cohesion->add(broken,
                      cohesive_shares(broken, first_new_facet),
                      [this](const unsigned int i) {
                        return particle_position(i);
                      });
    }



    std::vector<CohesiveBonds::Share>
    FractureModel::cohesive_shares(
      const std::vector<BondNetwork::BrokenBond> &broken,
      const unsigned int                          first_new_facet) const
    {
      const EFG::ParticleSet<3> &particles = body.particles();
      // V / S(n) at the owned end of each record, keyed by the ends'
      // global indices (owned, partner).
      using Key = std::pair<types::global_dof_index, types::global_dof_index>;
      std::map<Key, double>             end_area;
      std::vector<double>               records;
      std::vector<CohesiveBonds::Share> shares(broken.size());
      for (unsigned int k = 0; k < broken.size(); ++k)
        {
          const unsigned int i = broken[k].owned, j = broken[k].partner;
          const Tensor<1, 3> xi = particles.position(j) - particles.position(i);
          const Point<3>     middle  = particles.position(i) + 0.5 * xi;
          unsigned int       nearest = first_new_facet;
          for (unsigned int f = first_new_facet + 1; f < all_facets.size(); ++f)
            if (middle.distance_square(all_facets[f].centre) <
                middle.distance_square(all_facets[nearest].centre))
              nearest = f;
          const Tensor<1, 3> &normal = all_facets[nearest].normal;
          const double        moment = bond_network.crossing_moment(i, normal);
          shares[k].area =
            moment > 0 ? particle_masses[i] / density / moment : 0;
          shares[k].cosine = std::abs(xi * normal) / xi.norm();
          const Key key{particles.global_index(i), particles.global_index(j)};
          end_area[key] = shares[k].area;
          if (j >= particles.n_locally_owned())
            records.insert(records.end(),
                           {double(key.first),
                            double(key.second),
                            shares[k].area});
        }
      // The other ranks' ends of the bonds between ranks.
      for (const std::vector<double> &from_rank :
           Utilities::MPI::all_gather(particles.get_communicator(), records))
        for (unsigned int r = 0; r < from_rank.size(); r += 3)
          end_area[Key(from_rank[r], from_rank[r + 1])] = from_rank[r + 2];
      for (unsigned int k = 0; k < broken.size(); ++k)
        {
          const auto other =
            end_area.find(Key(particles.global_index(broken[k].partner),
                              particles.global_index(broken[k].owned)));
          if (other != end_area.end())
            shares[k].area = 0.5 * (shares[k].area + other->second);
        }
      return shares;
    }



    double
    FractureModel::dissipated_energy() const
    {
      return cohesion ? cohesion->dissipated_energy(
                          body.particles().get_communicator()) :
                        0.;
    }



    FractureModel::Peaks
    FractureModel::peaks() const
    {
      const std::vector<SymmetricTensor<2, 3>> smoothed =
        body.smoothed_stresses();
      Peaks peaks;
      peaks.quadrature_stress = peaks.smoothed_stress =
        -std::numeric_limits<double>::max();
      for (unsigned int q = 0; q < body.n_local_points(); ++q)
        if (body.is_active(q))
          {
            peaks.quadrature_stress =
              std::max(peaks.quadrature_stress,
                       eigenvalues(body.cauchy_stress(q))[0]);
            peaks.smoothed_stress =
              std::max(peaks.smoothed_stress, eigenvalues(smoothed[q])[0]);
            peaks.plastic_strain =
              std::max(peaks.plastic_strain, body.equivalent_plastic_strain(q));
          }
      const MPI_Comm comm = body.particles().get_communicator();
      peaks.quadrature_stress =
        Utilities::MPI::max(peaks.quadrature_stress, comm);
      peaks.smoothed_stress = Utilities::MPI::max(peaks.smoothed_stress, comm);
      peaks.plastic_strain  = Utilities::MPI::max(peaks.plastic_strain, comm);
      return peaks;
    }



    unsigned int
    FractureModel::n_fragments() const
    {
      return count_fragments(
        bond_network,
        particle_masses,
        parameters.fragment_mass_fraction,
        cohesion ? cohesion->holding_pairs() :
                   std::vector<std::pair<unsigned int, unsigned int>>());
    }



    std::pair<std::vector<CrackFacet>, std::vector<Tensor<1, 3>>>
    FractureModel::owned_facets() const
    {
      std::pair<std::vector<CrackFacet>, std::vector<Tensor<1, 3>>> result;
      for (unsigned int f = 0; f < all_facets.size(); ++f)
        if (local_point_of_facet[f] != numbers::invalid_unsigned_int)
          {
            result.first.push_back(all_facets[f]);
            result.second.push_back(
              body.point_displacement(local_point_of_facet[f]));
          }
      // The segments of the crack-tip model, on the first rank, displaced
      // by u_h at their centres.
      if (!tips)
        return result;
      std::vector<Point<3>> centres;
      for (unsigned int f = 0; f < all_facets.size(); ++f)
        if (f < is_segment.size() && is_segment[f])
          centres.push_back(all_facets[f].centre);
      const auto u = body.displacements_at(centres);
      if (Utilities::MPI::this_mpi_process(
            body.particles().get_communicator()) != 0)
        return result;
      unsigned int k = 0;
      for (unsigned int f = 0; f < all_facets.size(); ++f)
        if (f < is_segment.size() && is_segment[f])
          {
            result.first.push_back(all_facets[f]);
            result.second.push_back(u[k] ? *u[k] : Tensor<1, 3>());
            ++k;
          }
      return result;
    }



    void
    FractureModel::serialize(Archive &archive)
    {
      archive.section("FractureModel");
      visibility.serialize(archive);
      archive &bond_network;
      if (cohesion)
        archive &*cohesion;
      archive &all_facets &local_point_of_facet &is_segment &max_facet_radius;
      if (tips)
        archive &*tips;
      if (!archive.loading())
        return;
      facet_tree.clear();
      for (unsigned int f = 0; f < all_facets.size(); ++f)
        if (f >= is_segment.size() || !is_segment[f])
          facet_tree.insert(std::make_pair(all_facets[f].centre, f));
      const std::vector<BoundingBox<3>> regions =
        visibility.boxes_from(n_initial_obstacles);
      if (regions.empty())
        return;
      body.rebuild_near(regions, parameters.conditioning_ratio);
      for (EFG::ShapeTable<3> *table : attached)
        table->update(regions);
    }
  } // namespace Fracture
} // namespace meshfrac
