#include <algorithm>
#include <deal.II/base/symmetric_tensor.h>
#include <meshfrac/efg_solid/particle_coefficients.h>
#include <meshfrac/efg_solid/shape_table_entries.h>

namespace meshfrac
{
  namespace EFGSolid
  {
    using namespace dealii;
    using TimeIntegration::DistributedVector;



    void
    ParticleCoefficients::reinit(const EFG::ParticleSet<3> &particles)
    {
      partitioner = std::make_shared<Utilities::MPI::Partitioner>(
        particles.locally_owned_dofs(),
        particles.locally_relevant_dofs(),
        particles.get_communicator());
      vector_index.resize(particles.n_local());
      for (unsigned int i = 0; i < particles.n_local(); ++i)
        vector_index[i] = partitioner->global_to_local(particles.dof(i, 0));
    }



    void
    ParticleCoefficients::initialize_vector(DistributedVector &vector) const
    {
      vector.reinit(partitioner);
    }



    void
    ParticleCoefficients::gather_group(const EFG::ShapeTable<3> &table,
                                       const unsigned int        g,
                                       const DistributedVector  &u,
                                       Tensor<2, 3>             *result) const
    {
      const unsigned int  first     = table.group_particle_start[g];
      const unsigned int  n         = table.group_particle_start[g + 1] - first;
      const unsigned int *particles = table.group_particles.data() + first;
      if (buffer.size() < n)
        buffer.resize(n);
      for (unsigned int j = 0; j < n; ++j)
        {
          const unsigned int base = vector_index[particles[j]];
          for (unsigned int c = 0; c < 3; ++c)
            buffer[j][c] = u.local_element(base + c);
        }
      for (unsigned int q = table.group_point_start[g];
           q < table.group_point_start[g + 1];
           ++q, ++result)
        {
          Tensor<2, 3> F = unit_symmetric_tensor<3>();
          for (unsigned int e = table.entry_start[q];
               e < table.entry_start[q + 1];
               ++e)
            {
              const Tensor<1, 3> &uI = buffer[table.entry_local[e]];
              const Tensor<1, 3> &dN = table.gradients[e];
              for (unsigned int a = 0; a < 3; ++a)
                for (unsigned int b = 0; b < 3; ++b)
                  F[a][b] += uI[a] * dN[b];
            }
          *result = F;
        }
    }



    void
    ParticleCoefficients::deformation_gradients(
      const EFG::ShapeTable<3>  &table,
      const DistributedVector   &u,
      std::vector<Tensor<2, 3>> &result) const
    {
      for (unsigned int g = 0; g < table.n_groups(); ++g)
        gather_group(table, g, u, result.data() + table.group_point_start[g]);
    }



    void
    ParticleCoefficients::evaluate(const EFG::ShapeTable<3> &table,
                                   const unsigned int        g,
                                   const DistributedVector  &vector,
                                   Tensor<1, 3>             &value,
                                   Tensor<2, 3>             *gradient) const
    {
      value = 0;
      if (gradient)
        *gradient = 0;
      for_each_entry(table,
                     g,
                     [&](const unsigned int  i,
                         const double        N,
                         const Tensor<1, 3> &dN,
                         const unsigned int) {
                       const Tensor<1, 3> uI =
                         coefficient_at(vector, vector_index[i]);
                       value += N * uI;
                       if (gradient)
                         *gradient += outer_product(uI, dN);
                     });
    }



    void
    ParticleCoefficients::clear_buffer(const EFG::ShapeTable<3> &table,
                                       const unsigned int        g) const
    {
      const unsigned int n =
        table.group_particle_start[g + 1] - table.group_particle_start[g];
      if (buffer.size() < n)
        buffer.resize(n);
      std::fill(buffer.begin(), buffer.begin() + n, Tensor<1, 3>());
    }



    void
    ParticleCoefficients::add_buffer(const EFG::ShapeTable<3> &table,
                                     const unsigned int        g,
                                     DistributedVector        &vector) const
    {
      const unsigned int  first     = table.group_particle_start[g];
      const unsigned int  n         = table.group_particle_start[g + 1] - first;
      const unsigned int *particles = table.group_particles.data() + first;
      for (unsigned int j = 0; j < n; ++j)
        {
          const unsigned int base = vector_index[particles[j]];
          for (unsigned int c = 0; c < 3; ++c)
            vector.local_element(base + c) += buffer[j][c];
        }
    }
  } // namespace EFGSolid
} // namespace meshfrac
