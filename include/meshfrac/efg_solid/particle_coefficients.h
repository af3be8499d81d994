#ifndef meshfrac_efg_solid_particle_coefficients_h
#define meshfrac_efg_solid_particle_coefficients_h

#include <deal.II/base/array_view.h>
#include <deal.II/base/partitioner.h>
#include <deal.II/base/tensor.h>
#include <memory>
#include <meshfrac/efg/particle_set.h>
#include <meshfrac/efg/shape_table.h>
#include <meshfrac/time_integration/explicit_system.h>
#include <vector>

namespace meshfrac
{
  namespace EFGSolid
  {
    /**
     * The three coefficients per particle of an EFG field in a ghosted
     * TimeIntegration::DistributedVector (dof 3 I + c of global particle I),
     * and the group-wise access to them that the EFG solid's loops share:
     * per group of a shape table, gather the coefficients of the group's
     * particles once into a contiguous buffer (deformation gradients, u_h),
     * or accumulate per-particle contributions in that buffer and add them
     * to a vector once.
     */
    class ParticleCoefficients
    {
    public:
      /// The layout of the coefficients of the (owned and ghost) particles
      /// of @p particles.
      void
      reinit(const EFG::ParticleSet<3> &particles);

      /// Give @p vector the parallel layout (owned and ghost particles).
      void
      initialize_vector(TimeIntegration::DistributedVector &vector) const;

      /// The local vector element of component 0 of local particle @p i
      /// (components 1, 2 follow it).
      unsigned int
      local_element(const unsigned int i) const
      {
        return vector_index[i];
      }

      /// The coefficient of @p vector whose x component has local element
      /// @p first.
      /// Inline: it sits in the innermost loops of the explicit step.
      static dealii::Tensor<1, 3>
      coefficient_at(const TimeIntegration::DistributedVector &vector,
                     const unsigned int                        first)
      {
        dealii::Tensor<1, 3> u;
        for (unsigned int c = 0; c < 3; ++c)
          u[c] = vector.local_element(first + c);
        return u;
      }

      /**
       * Gather the coefficients of group @p g of @p table from @p u into the
       * buffer and write the deformation gradients F = I + sum_I u_I (x)
       * Grad N_I of its points to @p result (one per point of the group).
       */
      void
      gather_group(const EFG::ShapeTable<3>                 &table,
                   unsigned int                              g,
                   const TimeIntegration::DistributedVector &u,
                   dealii::Tensor<2, 3>                     *result) const;

      /// The deformation gradients of all points of @p table from the
      /// ghosted displacement @p u, into @p result (one per point).
      void
      deformation_gradients(const EFG::ShapeTable<3>                 &table,
                            const TimeIntegration::DistributedVector &u,
                            std::vector<dealii::Tensor<2, 3>> &result) const;

      /**
       * Add per-particle contributions of group @p g of @p table to
       * @p vector: @p accumulate(buffer) adds the contribution of the j-th
       * particle of the group (ShapeTable::entry_local) to buffer[j], which
       * starts at zero; the buffer then goes into the vector once.
       */
      template <typename Function>
      void
      scatter_group(const EFG::ShapeTable<3>           &table,
                    unsigned int                        g,
                    TimeIntegration::DistributedVector &vector,
                    const Function                     &accumulate) const
      {
        clear_buffer(table, g);
        accumulate(dealii::ArrayView<dealii::Tensor<1, 3>>(buffer));
        add_buffer(table, g, vector);
      }

      /**
       * u_h(X) (and its gradient, for @p gradient not null) at the points
       * of group @p g of @p table (built on the same particles), from the
       * ghosted vector @p vector.
       */
      void
      evaluate(const EFG::ShapeTable<3>                 &table,
               unsigned int                              g,
               const TimeIntegration::DistributedVector &vector,
               dealii::Tensor<1, 3>                     &value,
               dealii::Tensor<2, 3>                     *gradient) const;

    private:
      /// Zero the buffer for the particles of group @p g of @p table.
      void
      clear_buffer(const EFG::ShapeTable<3> &table, unsigned int g) const;

      /// Add the buffer of group @p g of @p table to @p vector.
      void
      add_buffer(const EFG::ShapeTable<3>           &table,
                 unsigned int                        g,
                 TimeIntegration::DistributedVector &vector) const;

      std::shared_ptr<const dealii::Utilities::MPI::Partitioner> partitioner;
      /// Local vector element of component 0 of each local particle.
      std::vector<unsigned int> vector_index;
      /// Reusable gather/scatter buffer (one coefficient per particle of a
      /// group).
      mutable std::vector<dealii::Tensor<1, 3>> buffer;
    };
  } // namespace EFGSolid
} // namespace meshfrac

#endif
