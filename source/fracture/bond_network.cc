#include <deal.II/base/mpi.h>
#include <deal.II/numerics/rtree.h>
#include <meshfrac/core/input_error.h>
#include <meshfrac/fracture/bond_network.h>

namespace meshfrac
{
  namespace Fracture
  {
    using namespace dealii;
    namespace bgi = boost::geometry::index;

    void
    BondNetwork::build(const EFG::NeighbourSearch<3> &search,
                       const EFG::Visibility<3>      &visibility)
    {
      particles = &search.get_particles();
      bond_start.assign(1, 0);
      partner.clear();
      // A bond joins two particles that lie in each other's support, so
      // that the relation is symmetric (ellipsoids of neighbouring
      // particles differ) and both owners of a bond across ranks keep it.
      // Both supports are shrunk by a relative tolerance: on a lattice many
      // pairs lie exactly at the support radius, and round-off (a rotated
      // lattice) must not decide whether they are bonded. For spheres this
      // is |X_i - X_j| < (1 - tolerance) min(r_i, r_j).
      constexpr double relative_tolerance = 1e-9;
      const auto       in_support = [this](const unsigned int centre,
                                     const unsigned int owner) {
        return particles->support_offset(owner, particles->position(centre))
                 .norm() <
               (1 - relative_tolerance) * particles->support_radius(owner);
      };
      std::vector<unsigned int> covering;
      for (unsigned int i = 0; i < particles->n_locally_owned(); ++i)
        {
          const Point<3> &x = particles->position(i);
          search.find(x, false, covering);
          for (const unsigned int j : covering)
            if (j != i && in_support(i, j) && in_support(j, i) &&
                !visibility.blocked(x, particles->position(j)))
              partner.push_back(j);
          bond_start.push_back(partner.size());
        }
      broken.assign(partner.size(), false);
      n_broken_local = 0;

      std::vector<std::pair<Point<3>, unsigned int>> owned;
      for (unsigned int i = 0; i < particles->n_locally_owned(); ++i)
        owned.emplace_back(particles->position(i), i);
      owned_tree = pack_rtree(owned);
    }



    bool
    BondNetwork::counted_here(const unsigned int i, const unsigned int b) const
    {
      return particles->global_index(i) < particles->global_index(partner[b]);
    }



    std::vector<BondNetwork::BrokenBond>
    BondNetwork::break_blocked(const EFG::Visibility<3>          &visibility,
                               const std::vector<BoundingBox<3>> &regions)
    {
      // A bond crossing a facet has an end within one bond length (at most
      // the largest support radius) of the facet's box.
      const unsigned int n_owned = particles->n_locally_owned();
      std::vector<bool>  candidate(n_owned, false);
      for (BoundingBox<3> region : regions)
        {
          region.extend(particles->max_support_radius());
          for (auto it = owned_tree.qbegin(bgi::intersects(region));
               it != owned_tree.qend();
               ++it)
            candidate[it->second] = true;
        }

      std::vector<BrokenBond> newly_broken;
      for (unsigned int i = 0; i < n_owned; ++i)
        if (candidate[i])
          for (unsigned int b = bond_start[i]; b < bond_start[i + 1]; ++b)
            if (!broken[b] &&
                visibility.blocked(particles->position(i),
                                   particles->position(partner[b])))
              {
                broken[b] = true;
                newly_broken.push_back({i, partner[b], counted_here(i, b)});
                n_broken_local += newly_broken.back().counted;
              }
      return newly_broken;
    }



    std::uint64_t
    BondNetwork::n_bonds() const
    {
      std::uint64_t local = 0;
      for (unsigned int i = 0; i + 1 < bond_start.size(); ++i)
        for (unsigned int b = bond_start[i]; b < bond_start[i + 1]; ++b)
          if (counted_here(i, b))
            ++local;
      return Utilities::MPI::sum(local, particles->get_communicator());
    }



    std::uint64_t
    BondNetwork::n_broken_bonds() const
    {
      return Utilities::MPI::sum(n_broken_local, particles->get_communicator());
    }



    double
    BondNetwork::crossing_moment(const unsigned int  i,
                                 const Tensor<1, 3> &normal) const
    {
      double sum = 0;
      for (unsigned int b = bond_start[i]; b < bond_start[i + 1]; ++b)
        {
          const Tensor<1, 3> xi =
            particles->position(partner[b]) - particles->position(i);
          sum += std::pow(xi * normal, 2) / xi.norm();
        }
      return 0.5 * sum;
    }



    std::vector<double>
    BondNetwork::damage() const
    {
      std::vector<double> result(bond_start.size() - 1, 0.);
      for (unsigned int i = 0; i < result.size(); ++i)
        {
          const unsigned int n        = bond_start[i + 1] - bond_start[i];
          unsigned int       n_broken = 0;
          for (unsigned int b = bond_start[i]; b < bond_start[i + 1]; ++b)
            n_broken += broken[b];
          result[i] = n > 0 ? double(n_broken) / n : 0.;
        }
      return result;
    }



    void
    BondNetwork::serialize(Archive &archive)
    {
      // The bonds themselves follow from the particles; their state is
      // which are broken.
      archive.section("BondNetwork");
      std::uint64_t n_bonds = broken.size();
      archive      &n_bonds;
      require_input(n_bonds == broken.size(),
                    "the checkpoint holds another bond network (another "
                    "mesh or partition)");
      archive &broken &n_broken_local;
    }
  } // namespace Fracture
} // namespace meshfrac
