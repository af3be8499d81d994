#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/partitioner.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <map>
#include <meshfrac/fracture/fragment_count.h>
#include <numeric>

namespace meshfrac
{
  namespace Fracture
  {
    using namespace dealii;

    namespace
    {
      /// Union-find with path halving.
      class DisjointSets
      {
      public:
        explicit DisjointSets(const unsigned int n)
          : parent(n)
        {
          std::iota(parent.begin(), parent.end(), 0u);
        }

        unsigned int
        find(unsigned int i)
        {
          while (parent[i] != i)
            i = parent[i] = parent[parent[i]];
          return i;
        }

        void
        unite(const unsigned int i, const unsigned int j)
        {
          const unsigned int a = find(i), b = find(j);
          if (a != b)
            parent[std::max(a, b)] = std::min(a, b);
        }

      private:
        std::vector<unsigned int> parent;
      };
    } // namespace



    unsigned int
    count_fragments(
      const BondNetwork         &bonds,
      const std::vector<double> &masses,
      const double               min_mass_fraction,
      const std::vector<std::pair<unsigned int, unsigned int>> &holding)
    {
      const EFG::ParticleSet<3> &particles = bonds.get_particles();
      const MPI_Comm             comm      = particles.get_communicator();
      const unsigned int         n_owned   = particles.n_locally_owned();
      const unsigned int         n_local   = particles.n_local();

      // One label per particle, laid out by global particle index.
      IndexSet owned(particles.n_global()), relevant(particles.n_global());
      for (unsigned int i = 0; i < n_local; ++i)
        (i < n_owned ? owned : relevant).add_index(particles.global_index(i));
      relevant.add_indices(owned);
      owned.compress();
      relevant.compress();
      const auto partitioner =
        std::make_shared<Utilities::MPI::Partitioner>(owned, relevant, comm);
      LinearAlgebra::distributed::Vector<double> label(partitioner);
      std::vector<unsigned int>                  element(n_local);
      for (unsigned int i = 0; i < n_local; ++i)
        element[i] = partitioner->global_to_local(particles.global_index(i));
      for (unsigned int i = 0; i < n_owned; ++i)
        label.local_element(element[i]) = particles.global_index(i);
      label.update_ghost_values();

      DisjointSets pieces(n_local);
      for (unsigned int i = 0; i < n_owned; ++i)
        bonds.for_each_intact_bond(i, [&](const unsigned int j) {
          pieces.unite(i, j);
        });
      for (const auto &[i, j] : holding)
        pieces.unite(i, j);
      std::vector<double> smallest(n_local);
      bool                changed = true;
      while (changed)
        {
          std::fill(smallest.begin(),
                    smallest.end(),
                    std::numeric_limits<double>::max());
          for (unsigned int i = 0; i < n_local; ++i)
            {
              double &s = smallest[pieces.find(i)];
              s         = std::min(s, label.local_element(element[i]));
            }
          std::vector<double> before(n_owned);
          for (unsigned int i = 0; i < n_owned; ++i)
            before[i] = label.local_element(element[i]);
          label.zero_out_ghost_values();
          for (unsigned int i = 0; i < n_local; ++i)
            label.local_element(element[i]) = smallest[pieces.find(i)];
          label.compress(VectorOperation::min);
          bool local_change = false;
          for (unsigned int i = 0; i < n_owned; ++i)
            local_change |= label.local_element(element[i]) != before[i];
          changed = Utilities::MPI::logical_or(local_change, comm);
          label.update_ghost_values();
        }

      // Mass per piece, summed on rank 0.
      std::map<double, double> piece_mass;
      for (unsigned int i = 0; i < n_owned; ++i)
        piece_mass[label.local_element(element[i])] += masses[i];
      const auto all =
        Utilities::MPI::gather(comm,
                               std::vector<std::pair<double, double>>(
                                 piece_mass.begin(), piece_mass.end()));
      unsigned int count = 0;
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::map<double, double> total;
          double                   total_mass = 0;
          for (const auto &rank : all)
            for (const auto &[piece, mass] : rank)
              {
                total[piece] += mass;
                total_mass += mass;
              }
          for (const auto &[piece, mass] : total)
            if (mass >= min_mass_fraction * total_mass)
              ++count;
        }
      return Utilities::MPI::broadcast(comm, count, 0);
    }
  } // namespace Fracture
} // namespace meshfrac
