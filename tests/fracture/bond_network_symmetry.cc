// The bond network is the symmetric relation of doc/theory.md section 4.5
// on every partition: particles I and J are bonded when each lies in the
// other's support, |T_I (X_J - X_I)| < (1 - 1e-9) r_I and |T_J (X_I - X_J)|
// < (1 - 1e-9) r_J (no obstacle here).
//
// Set-up: the thick wall of issue 18 (tests/tube_mesh_tools.h: OD 41.3 mm,
// 6 mm wall, 2 cells of 3 mm through it, 0.83 .. 1.17 mm around, 1 mm
// along, 4 mm long), particles on the vertices, spheres and ellipsoids of
// factor 2. The cells are 3:1 and their size around changes through the
// wall, so neighbouring ellipsoids differ: many pairs are covered one way
// only (counted, and required to be more than 1% of the bonds, 7.3%
// measured, so that the test sees a one-sided relation), which is how 1 and
// 2 ranks once held different networks.
//
// Reference: a brute-force pass over all pairs of the gathered particles
// (every rank sees all of them). Required, exactly (the relation is
// geometric): every owned particle has as many bonds as the brute force
// gives it and every partner lies in the particle's support and the
// particle in its partner's; n_bonds() is the brute-force number of pairs;
// the same output on 1 and 2 ranks.

#include "efg/efg_test_tools.h"
#include "tests.h"
#include "tube_mesh_tools.h"

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <iostream>
#include <map>
#include <meshfrac/efg/neighbour_search.h>
#include <meshfrac/efg/particle_set.h>
#include <meshfrac/efg/visibility.h>
#include <meshfrac/fracture/bond_network.h>

using namespace dealii;
using namespace meshfrac;

namespace
{
  constexpr double relative_tolerance = 1e-9;

  /// A particle as every rank sees it after the gather.
  struct Particle
  {
    Point<3>              position;
    double                radius;
    SymmetricTensor<2, 3> stretch;
  };

  /// Does @p owner's support, shrunk by the tolerance, hold @p x?
  bool
  holds(const Particle &owner, const Point<3> &x)
  {
    return (owner.stretch * (x - owner.position)).norm() <
           (1 - relative_tolerance) * owner.radius;
  }

  /// The owned particles of all ranks by global index.
  std::map<types::global_dof_index, Particle>
  gather(const EFG::ParticleSet<3> &particles)
  {
    std::vector<double> packed;
    for (unsigned int i = 0; i < particles.n_locally_owned(); ++i)
      {
        packed.push_back(particles.global_index(i));
        for (unsigned int d = 0; d < 3; ++d)
          packed.push_back(particles.position(i)[d]);
        packed.push_back(particles.support_radius(i));
        for (unsigned int k = 0; k < 6; ++k)
          packed.push_back(particles.support_stretch(i).access_raw_entry(k));
      }
    std::map<types::global_dof_index, Particle> all;
    for (const std::vector<double> &part :
         Utilities::MPI::all_gather(MPI_COMM_WORLD, packed))
      for (std::size_t p = 0; p < part.size(); p += 11)
        {
          Particle particle;
          for (unsigned int d = 0; d < 3; ++d)
            particle.position[d] = part[p + 1 + d];
          particle.radius = part[p + 4];
          for (unsigned int k = 0; k < 6; ++k)
            particle.stretch.access_raw_entry(k) = part[p + 5 + k];
          all[static_cast<types::global_dof_index>(part[p])] = particle;
        }
    return all;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;

  parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
  meshfrac_test::mesh_tube(meshfrac_test::thick_wall_geometry(0.004), tria);

  for (const auto shape : {EFG::EFGParameters::SupportShape::sphere,
                           EFG::EFGParameters::SupportShape::ellipsoid})
    {
      const std::string name =
        EFG::EFGParameters::support_shape_names().name(shape);
      const meshfrac_test::ShapedSupports supports(tria, shape);
      const EFG::ParticleSet<3>          &particles = supports.particles;
      EFG::Visibility<3>                  visibility;
      Fracture::BondNetwork               bonds;
      bonds.build(supports.search, visibility);

      // Brute force over all pairs: the degree of every particle, the
      // number of bonds and of the pairs covered one way only.
      const auto all = gather(particles);
      std::map<types::global_dof_index, unsigned int> degree;
      std::uint64_t n_pairs = 0, n_one_sided = 0;
      for (auto a = all.begin(); a != all.end(); ++a)
        for (auto b = std::next(a); b != all.end(); ++b)
          {
            const bool ab = holds(a->second, b->second.position);
            const bool ba = holds(b->second, a->second.position);
            if (ab && ba)
              {
                ++n_pairs;
                ++degree[a->first];
                ++degree[b->first];
              }
            else if (ab != ba)
              ++n_one_sided;
          }

      // The network of each owned particle against the brute force.
      unsigned int wrong_degree = 0, not_mutual = 0;
      for (unsigned int i = 0; i < particles.n_locally_owned(); ++i)
        {
          const Particle &self    = all.at(particles.global_index(i));
          unsigned int    n_bonds = 0;
          bonds.for_each_intact_bond(i, [&](const unsigned int j) {
            ++n_bonds;
            const Particle &other = all.at(particles.global_index(j));
            if (!holds(self, other.position) || !holds(other, self.position))
              ++not_mutual;
          });
          const auto expected = degree.find(particles.global_index(i));
          if (n_bonds != (expected == degree.end() ? 0 : expected->second))
            ++wrong_degree;
        }
      wrong_degree = Utilities::MPI::sum(wrong_degree, MPI_COMM_WORLD);
      not_mutual   = Utilities::MPI::sum(not_mutual, MPI_COMM_WORLD);

      log << name << ": " << all.size() << " particles, " << n_pairs
          << " mutual pairs, " << n_one_sided
          << " pairs covered one way only; n_bonds() " << bonds.n_bonds()
          << '\n';
      log.check(wrong_degree == 0,
                name + ": every particle has the brute-force number of bonds");
      log.check(not_mutual == 0,
                name + ": every bond joins particles in each other's support");
      log.check(bonds.n_bonds() == n_pairs,
                name + ": n_bonds() is the number of mutual pairs");
      if (shape == EFG::EFGParameters::SupportShape::ellipsoid)
        log.check(n_one_sided > n_pairs / 100,
                  name + ": more than 1% as many one-way pairs as bonds");
    }
  return log.status();
}
