#ifndef meshfrac_solvers_efg_explicit_system_h
#define meshfrac_solvers_efg_explicit_system_h

#include <array>
#include <deal.II/base/tensor.h>
#include <deal.II/distributed/tria.h>
#include <memory>
#include <meshfrac/efg/efg_parameters.h>
#include <meshfrac/efg/neighbour_search.h>
#include <meshfrac/efg/particle_set.h>
#include <meshfrac/efg/shape_table.h>
#include <meshfrac/efg/visibility.h>
#include <meshfrac/loading/pressure_history.h>
#include <meshfrac/material/material_model.h>
#include <meshfrac/solvers/explicit_system.h>
#include <vector>

namespace meshfrac
{
  namespace Solvers
  {
    /**
     * The total-Lagrangian EFG discretisation of the solid tube as an
     * ExplicitSystem (physics.md 1, 2): three displacement coefficients per
     * particle in a ghosted DistributedVector (dof 3 I + c of global
     * particle I), row-sum lumped mass M_I = rho0 sum_q N_I(X_q) JxW_q, and
     * per step
     *
     *  - the internal force: gather the coefficients of each cell's
     *    particles, F = I + sum_I u_I (x) Grad N_I at every quadrature point,
     *    one batched material update for all points of the rank, scatter
     *    f_I += P Grad N_I JxW, compress(add);
     *  - the external force: the pressure of the PressureHistory on the
     *    inner surface (boundary id inner_surface) as a follower load,
     *    t dA = -p J F^-T N dA0 (N the outward reference normal, so that a
     *    positive internal pressure pushes the wall outwards; Nanson's
     *    formula gives the current area and normal), p evaluated at the
     *    reference axial position of the face quadrature point.
     *
     * Fixed ends (Axial constraint = fixed ends): the MLS functions are not
     * interpolating, so the axial coefficient u_I,x of every particle whose
     * support reaches an end plane (|X_I,x - x_end| < r_I) is held at zero.
     * Then every particle contributing to u_h at a point of an end face is
     * constrained and u_h,x = 0 there exactly; the price is a slightly
     * stiffer band of one support radius at each end (axial motion only;
     * radial motion stays free).
     *
     * Stable time step: min over the background cells of the shortest edge
     * (the particle spacing for particles on the mesh vertices) divided by
     * the largest dilatational wave speed of the material states; the
     * integrator multiplies it by the Courant factor.
     */
    class EFGExplicitSystem : public ExplicitSystem
    {
    public:
      /**
       * Build particles, neighbour search and shape tables on @p tria
       * (which must outlive this object). @p visibility (may be null: no
       * obstacles) must outlive it too. @p tube_length locates the far end
       * for the fixed-end constraint. Collective.
       */
      EFGExplicitSystem(
        const dealii::parallel::distributed::Triangulation<3> &tria,
        const EFG::EFGParameters                              &parameters,
        const EFG::Visibility<3>                              *visibility,
        std::unique_ptr<Material::MaterialModel>               material,
        std::unique_ptr<Loading::PressureHistory>              pressure,
        bool                                                   fixed_ends,
        double                                                 tube_length);

      void
      initialize_vector(DistributedVector &vector) const override;

      const DistributedVector &
      lumped_mass() const override
      {
        return mass;
      }

      void
      compute_forces(double                   time,
                     double                   time_step,
                     const DistributedVector &displacement,
                     const DistributedVector &velocity,
                     DistributedVector       &internal_force,
                     DistributedVector       &external_force,
                     double                  &plastic_work) override;

      void
      apply_constraints(DistributedVector &acceleration) const override;

      double
      stable_time_step() const override;

      /// The particles (owned and ghosts).
      const EFG::ParticleSet<3> &
      particles() const
      {
        return particle_set;
      }

      /// The displacement of the last compute_forces(), with ghosts.
      const DistributedVector &
      ghosted_displacement() const
      {
        return u_ghosted;
      }

      /// The neighbour search (for shape functions at further points).
      const EFG::NeighbourSearch<3> &
      neighbour_search() const
      {
        return *search;
      }

      /// Total number of cell quadrature points on all ranks.
      dealii::types::global_dof_index
      n_quadrature_points() const;

      /// Sum of the cell quadrature weights on all ranks [m^3].
      double
      material_volume() const;

      /// Number of axially constrained particles on all ranks.
      dealii::types::global_dof_index
      n_constrained_particles() const;

      /// Bytes of shape data per cell quadrature point (this rank).
      double
      bytes_per_point() const
      {
        return cells.bytes_per_point();
      }

      /**
       * Project per-point data to the owned particles by the lumped L2
       * projection d_I = sum_q N_I d_q JxW / sum_q N_I JxW, for output:
       * column k of the result (n_locally_owned x 4) holds the von Mises
       * stress, the max principal Cauchy stress, the equivalent plastic
       * strain and the temperature. Collective.
       */
      std::vector<std::array<double, 4>>
      particle_fields() const;

      /**
       * u_h(X) (and its gradient, for @p gradient not null) at the points
       * of the shape table @p table (built by the caller on the particles of
       * this system) for group @p g, from the ghosted vector @p vector.
       */
      void
      evaluate(const EFG::ShapeTable<3> &table,
               unsigned int              g,
               const DistributedVector  &vector,
               dealii::Tensor<1, 3>     &value,
               dealii::Tensor<2, 3>     *gradient) const;

    private:
      /// Gather the deformation gradients of the points of @p table into
      /// @p result, from the ghosted displacement.
      void
      deformation_gradients(const EFG::ShapeTable<3>          &table,
                            const DistributedVector           &u,
                            std::vector<dealii::Tensor<2, 3>> &result) const;

      /// Zero the buffer for the particles of group @p g of @p table.
      void
      clear_buffer(const EFG::ShapeTable<3> &table, unsigned int g) const;

      /// Add the buffer of group @p g of @p table to @p vector.
      void
      add_buffer(const EFG::ShapeTable<3> &table,
                 unsigned int              g,
                 DistributedVector        &vector) const;

      const dealii::parallel::distributed::Triangulation<3> &tria;
      EFG::ParticleSet<3>                                    particle_set;
      std::unique_ptr<EFG::NeighbourSearch<3>>               search;
      EFG::ShapeTable<3>                                     cells;
      EFG::ShapeTable<3>                                     faces;
      /// Groups of the face table on the inner surface.
      std::vector<unsigned int>                 pressure_groups;
      std::unique_ptr<Material::MaterialModel>  material;
      std::unique_ptr<Loading::PressureHistory> pressure;
      std::shared_ptr<const dealii::Utilities::MPI::Partitioner> partitioner;
      /// Local vector element of component 0 of each local particle.
      std::vector<unsigned int> vector_index;
      DistributedVector         mass;
      /// Ghosted copy of the displacement of the last compute_forces().
      DistributedVector u_ghosted;
      /// Owned particles whose axial coefficient is held at zero.
      std::vector<unsigned int> constrained;
      double                    min_spacing = 0;

      // Per cell quadrature point (all points of the rank, table order).
      std::vector<dealii::Tensor<2, 3>>         F_old, F_new, P;
      std::vector<Material::MaterialPointState> states;
      std::vector<double>                       plastic_increment;
      double                                    plastic_work_local = 0;

      // Per pressure face point.
      std::vector<dealii::Tensor<2, 3>> F_face;
      std::vector<double>               face_x, face_p;
      /// Reusable gather/scatter buffer (3 per particle of a group).
      mutable std::vector<dealii::Tensor<1, 3>> buffer;
    };
  } // namespace Solvers
} // namespace meshfrac

#endif
