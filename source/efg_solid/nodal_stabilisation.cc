#include <algorithm>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/lac/vector_operation.h>
#include <meshfrac/core/kernel_clones.h>
#include <meshfrac/efg_solid/nodal_stabilisation.h>

namespace meshfrac
{
  namespace EFGSolid
  {
    using namespace dealii;
    using TimeIntegration::DistributedVector;



    NodalStabilisation::NodalStabilisation(
      EFG::ShapeTable<3>         &cell_table,
      const EFG::ParticleSet<3>  &particles,
      const ParticleCoefficients &coefficients,
      const double                modulus,
      const unsigned int          neighbours)
      : cells(cell_table)
      , particles(particles)
      , coefficients(coefficients)
      , modulus(modulus)
      , neighbours(neighbours)
    {
      coefficients.initialize_vector(diagonal);
      reinit(std::vector<bool>(cells.n_points(), true));
    }



    void
    NodalStabilisation::reinit(const std::vector<bool> &active)
    {
      AssertDimension(active.size(), cells.n_points());
      // The nearest particles first: the sums run over the first n_fit
      // entries of each point.
      if (neighbours > 0)
        cells.put_nearest_entries_first(neighbours);
      index_entries();
      initialize_fits(active);
      assemble_diagonal();
    }



    void
    NodalStabilisation::index_entries()
    {
      entry_particle.resize(cells.n_entries());
      entry_dof.resize(cells.n_entries());
      for (unsigned int g = 0; g < cells.n_groups(); ++g)
        for (unsigned int e = cells.entry_start[cells.group_point_start[g]];
             e < cells.entry_start[cells.group_point_start[g + 1]];
             ++e)
          {
            entry_particle[e] =
              cells.group_particles[cells.group_particle_start[g] +
                                    cells.entry_local[e]];
            entry_dof[e] = coefficients.local_element(entry_particle[e]);
          }
    }



    void
    NodalStabilisation::initialize_fits(const std::vector<bool> &active)
    {
      // Per entry dX_J = X_J - X, per point the constant sums and
      // c = 2 alpha M V / sum_J |dX_J|^2.
      fit.assign(cells.n_points(), LinearFit());
      for (unsigned int q = 0; q < cells.n_points(); ++q)
        {
          const unsigned int n =
            cells.entry_start[q + 1] - cells.entry_start[q];
          fit[q].n_fit = neighbours > 0 ? std::min(neighbours, n) : n;
          for (unsigned int e = cells.entry_start[q];
               e < cells.entry_start[q] + fit[q].n_fit;
               ++e)
            {
              const Tensor<1, 3> dX =
                particles.position(entry_particle[e]) - cells.points[q];
              fit[q].s1 += dX;
              fit[q].s2 += outer_product(dX, dX);
            }
          const double m = trace(fit[q].s2);
          fit[q].coefficient =
            active[q] && m > 0 ? 2 * modulus * cells.JxW[q] / m : 0;
        }
    }



    void
    NodalStabilisation::deactivate(const unsigned int q)
    {
      fit[q].coefficient = 0;
    }



    void
    NodalStabilisation::assemble_diagonal()
    {
      // Per particle the sum of c over the points whose sums hold it.
      diagonal = 0;
      for (unsigned int q = 0; q < cells.n_points(); ++q)
        for (unsigned int e = cells.entry_start[q];
             e < cells.entry_start[q] + fit[q].n_fit;
             ++e)
          for (unsigned int c = 0; c < 3; ++c)
            diagonal.local_element(entry_dof[e] + c) += fit[q].coefficient;
      diagonal.compress(VectorOperation::add);
    }



    MESHFRAC_KERNEL_CLONES Tensor<2, 3>
    NodalStabilisation::gather(const unsigned int q, const DistributedVector &u)
    {
      // One pass over the entries: F, and over the first n_fit entries
      // (the nearest particles) the sums of the deviations
      // z_J = u_J - u_h - G dX_J (G = F - I, dX_J = X_J - X):
      // Z = U - n_fit u_h - G s1, S = sum_J z_J (x) dX_J = B - u_h (x) s1 -
      // G s2, with U = sum_J u_J, B = sum_J u_J (x) dX_J and the constant
      // sums s1 = sum_J dX_J, s2 = sum_J dX_J (x) dX_J. The force on
      // particle K is then c (u_K - u_h - G dX_K - N_K Z - S Grad N_K) for K
      // in the sums and c (-N_K Z - S Grad N_K) for the others: the term
      // c u_K is the diagonal (add_diagonal_force()), the others are
      // scattered by scatter().
      const Point<3>    &X     = cells.points[q];
      LinearFit         &f     = fit[q];
      const unsigned int first = cells.entry_start[q];
      const unsigned int split = first + f.n_fit;
      Tensor<2, 3>       F     = unit_symmetric_tensor<3>(), B;
      Tensor<1, 3>       u_h, U;
      for (unsigned int e = first; e < split; ++e)
        {
          const Tensor<1, 3> uJ =
            ParticleCoefficients::coefficient_at(u, entry_dof[e]);
          const Tensor<1, 3> &dN = cells.gradients[e];
          const Tensor<1, 3>  dX = particles.position(entry_particle[e]) - X;
          for (unsigned int a = 0; a < 3; ++a)
            for (unsigned int b = 0; b < 3; ++b)
              {
                F[a][b] += uJ[a] * dN[b];
                B[a][b] += uJ[a] * dX[b];
              }
          u_h += cells.values[e] * uJ;
          U += uJ;
        }
      for (unsigned int e = split; e < cells.entry_start[q + 1]; ++e)
        {
          const Tensor<1, 3> uJ =
            ParticleCoefficients::coefficient_at(u, entry_dof[e]);
          const Tensor<1, 3> &dN = cells.gradients[e];
          for (unsigned int a = 0; a < 3; ++a)
            for (unsigned int b = 0; b < 3; ++b)
              F[a][b] += uJ[a] * dN[b];
          u_h += cells.values[e] * uJ;
        }
      const Tensor<2, 3> G = F - unit_symmetric_tensor<3>();
      f.u_h                = u_h;
      f.Z                  = U - double(f.n_fit) * u_h - G * f.s1;
      f.S                  = B - outer_product(u_h, f.s1) - G * f.s2;
      return F;
    }



    MESHFRAC_KERNEL_CLONES void
    NodalStabilisation::scatter(const unsigned int  q,
                                const Tensor<2, 3> &P,
                                const Tensor<2, 3> &F,
                                DistributedVector  &internal_force) const
    {
      // P Grad N JxW and the stabilisation force without its diagonal part
      // (gather()).
      const Point<3>    &X     = cells.points[q];
      const double       c     = fit[q].coefficient;
      const unsigned int first = cells.entry_start[q];
      const unsigned int split = first + fit[q].n_fit;
      const Tensor<2, 3> PJ    = P * cells.JxW[q] - c * fit[q].S;
      const Tensor<2, 3> cG    = c * (F - unit_symmetric_tensor<3>());
      const Tensor<1, 3> cZ = c * fit[q].Z, cuh = c * fit[q].u_h;
      const auto add = [&](const unsigned int e, const Tensor<1, 3> &f) {
        for (unsigned int k = 0; k < 3; ++k)
          internal_force.local_element(entry_dof[e] + k) += f[k];
      };
      for (unsigned int e = first; e < split; ++e)
        add(e,
            PJ * cells.gradients[e] -
              cG * (particles.position(entry_particle[e]) - X) -
              cells.values[e] * cZ - cuh);
      for (unsigned int e = split; e < cells.entry_start[q + 1]; ++e)
        add(e, PJ * cells.gradients[e] - cells.values[e] * cZ);
    }



    double
    NodalStabilisation::energy(const DistributedVector &u) const
    {
      double total = 0;
      for (unsigned int q = 0; q < cells.n_points(); ++q)
        total += point_energy(q, u);
      return total;
    }



    double
    NodalStabilisation::point_energy(const unsigned int       q,
                                     const DistributedVector &u) const
    {
      // c / 2 = alpha M V / m, z_J directly from the fit of the point's F
      // and u_h (not from the sums that gather() keeps).
      Tensor<2, 3> G;
      Tensor<1, 3> u_h;
      for (unsigned int e = cells.entry_start[q]; e < cells.entry_start[q + 1];
           ++e)
        {
          const Tensor<1, 3> uJ =
            ParticleCoefficients::coefficient_at(u, entry_dof[e]);
          G += outer_product(uJ, cells.gradients[e]);
          u_h += cells.values[e] * uJ;
        }
      double sum = 0;
      for (unsigned int e = cells.entry_start[q];
           e < cells.entry_start[q] + fit[q].n_fit;
           ++e)
        sum += (ParticleCoefficients::coefficient_at(u, entry_dof[e]) - u_h -
                G * (particles.position(entry_particle[e]) - cells.points[q]))
                 .norm_square();
      return 0.5 * fit[q].coefficient * sum;
    }



    void
    NodalStabilisation::add_diagonal_force(
      const DistributedVector &u,
      DistributedVector       &internal_force) const
    {
      for (unsigned int i = 0; i < particles.n_locally_owned(); ++i)
        for (unsigned int c = 0; c < 3; ++c)
          {
            const unsigned int k = coefficients.local_element(i) + c;
            internal_force.local_element(k) +=
              diagonal.local_element(k) * u.local_element(k);
          }
    }
  } // namespace EFGSolid
} // namespace meshfrac
