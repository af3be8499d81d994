#ifndef meshfrac_tests_efg_test_tools_h
#define meshfrac_tests_efg_test_tools_h

// Helpers shared by the EFG tests: a deterministic irregular particle cloud,
// the MLS identities and the particles of a mesh with their search.

#include "tests.h"

#include <array>
#include <cmath>
#include <deal.II/base/point.h>
#include <deal.II/distributed/tria.h>
#include <meshfrac/efg/efg_parameters.h>
#include <meshfrac/efg/efg_values.h>
#include <meshfrac/efg/neighbour_search.h>
#include <meshfrac/efg/particle_set.h>
#include <meshfrac/efg/shape_table.h>
#include <vector>

namespace meshfrac_test
{
  /// A pseudo-random number in [-1, 1] that depends only on @p x and @p salt
  /// (so that 1 and 2 MPI ranks perturb a particle alike).
  inline double
  hash_noise(const dealii::Point<3> &x, const unsigned int salt)
  {
    const double s =
      std::sin(12.9898 * x[0] + 78.233 * x[1] + 37.719 * x[2] + 4.1 * salt) *
      43758.5453;
    return 2 * (s - std::floor(s)) - 1;
  }

  /**
   * Move every owned particle of @p particles, except those on the boundary
   * of the box [lower, upper], by up to @p amplitude x its support radius /
   * support factor in each direction; keep volumes and radii; exchange the
   * ghosts anew.
   */
  inline void
  perturb_interior_particles(
    meshfrac::EFG::ParticleSet<3>                         &particles,
    const dealii::parallel::distributed::Triangulation<3> &tria,
    const dealii::Point<3>                                &lower,
    const dealii::Point<3>                                &upper,
    const double                                           amplitude,
    const double                                           support_factor,
    const double                                           ghost_reach)
  {
    std::vector<dealii::Point<3>> positions;
    std::vector<double>           volumes, radii;
    for (unsigned int i = 0; i < particles.n_locally_owned(); ++i)
      {
        dealii::Point<3> x        = particles.position(i);
        bool             boundary = false;
        for (unsigned int d = 0; d < 3; ++d)
          boundary = boundary || std::abs(x[d] - lower[d]) < 1e-12 ||
                     std::abs(x[d] - upper[d]) < 1e-12;
        if (!boundary)
          {
            const dealii::Point<3> original = x;
            for (unsigned int d = 0; d < 3; ++d)
              x[d] += amplitude * particles.support_radius(i) / support_factor *
                      hash_noise(original, d);
          }
        positions.push_back(x);
        volumes.push_back(particles.volume(i));
        radii.push_back(particles.support_radius(i));
      }
    particles.reinit(tria, positions, volumes, radii, ghost_reach);
  }

  /**
   * Largest violation of the four MLS identities over all points of a
   * table, on all ranks: |sum N - 1|, |sum N X - x|, r |sum grad N| and
   * r |sum X (x) grad N - I| / @p length, with @p radius r the unit of the
   * gradients and @p length the size of the domain (the unit of the last).
   */
  inline std::array<double, 4>
  identity_errors(const meshfrac::EFG::ShapeTable<3>  &table,
                  const meshfrac::EFG::ParticleSet<3> &particles,
                  const double                         radius,
                  const double                         length)
  {
    using namespace dealii;
    std::array<double, 4>       worst = {{0, 0, 0, 0}};
    meshfrac::EFG::EFGValues<3> values(table);
    for (unsigned int g = 0; g < table.n_groups(); ++g)
      {
        values.reinit_group(g);
        const auto indices = values.particle_indices();
        for (unsigned int q = 0; q < values.n_quadrature_points(); ++q)
          {
            double       sum_n = 0;
            Point<3>     sum_nx;
            Tensor<1, 3> sum_grad;
            Tensor<2, 3> sum_x_grad;
            const auto   s = values.support(q);
            for (unsigned int k = 0; k < s.n; ++k)
              {
                const Point<3> &x = particles.position(indices[s.local[k]]);
                sum_n += s.values[k];
                sum_nx += s.values[k] * x;
                sum_grad += s.gradients[k];
                sum_x_grad += outer_product(Tensor<1, 3>(x), s.gradients[k]);
              }
            // The dense FEValues-like view must agree with the sparse one.
            double dense_sum = 0;
            for (unsigned int i = 0; i < values.n_particles(); ++i)
              dense_sum += values.shape_value(i, q);
            // NaN-propagating maxima: a NaN fails the checks.
            worst[0] =
              nan_max(worst[0],
                      nan_max(std::abs(sum_n - 1), std::abs(dense_sum - 1)));
            worst[1] =
              nan_max(worst[1], (sum_nx - values.quadrature_point(q)).norm());
            worst[2] = nan_max(worst[2], radius * sum_grad.norm());
            worst[3] =
              nan_max(worst[3],
                      radius *
                        (sum_x_grad - unit_symmetric_tensor<3>()).norm() /
                        length);
          }
      }
    for (double &w : worst)
      w = nan_max_over_ranks(w, MPI_COMM_WORLD);
    return worst;
  }
  /**
   * The particles on the vertices of @p tria with supports of @p shape (every
   * other EFG entry at its default) and the neighbour search over them.
   */
  struct ShapedSupports
  {
    ShapedSupports(
      const dealii::parallel::distributed::Triangulation<3> &tria,
      const meshfrac::EFG::EFGParameters::SupportShape       shape)
      : parameters(with_shape(shape))
      , particles(built(tria, parameters))
      , search(particles, parameters.fallback_support_factor)
    {}

    /// The EFG entries: the defaults with @p shape.
    meshfrac::EFG::EFGParameters      parameters;
    /// The particles on the vertices.
    meshfrac::EFG::ParticleSet<3>     particles;
    /// The search over their supports.
    meshfrac::EFG::NeighbourSearch<3> search;

  private:
    static meshfrac::EFG::EFGParameters
    with_shape(const meshfrac::EFG::EFGParameters::SupportShape shape)
    {
      meshfrac::EFG::EFGParameters parameters;
      parameters.support_shape = shape;
      return parameters;
    }

    static meshfrac::EFG::ParticleSet<3>
    built(const dealii::parallel::distributed::Triangulation<3> &tria,
          const meshfrac::EFG::EFGParameters                    &parameters)
    {
      meshfrac::EFG::ParticleSet<3> particles;
      particles.build(tria, parameters);
      return particles;
    }
  };
} // namespace meshfrac_test

#endif
