#ifndef meshfrac_efg_efg_parameters_h
#define meshfrac_efg_efg_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <meshfrac/core/choice.h>

namespace meshfrac
{
  namespace EFG
  {
    /**
     * Subsection EFG: how the element-free Galerkin discretisation is built
     * from the background mesh (particles, supports, quadrature, MLS
     * conditioning, visibility) and the parameters of the static EFG solver.
     */
    struct EFGParameters
    {
      /// Where the particles are (EFG/Particle placement).
      enum class ParticlePlacement
      {
        /// The vertices of the background mesh.
        mesh_vertices,
        /// The centres of the background cells.
        cell_centres
      };

      /**
       * The shape of the particles' supports (EFG/Support shape;
       * doc/theory.md section 2.3).
       */
      enum class SupportShape
      {
        /// A ball of radius factor x the longest edge of the particle's
        /// cells.
        sphere,
        /// An ellipsoid along the directions of the particle's cells with
        /// semi-axes factor x the cell spacing in each direction.
        ellipsoid
      };

      /// Where the explicit solver integrates the internal force
      /// (EFG/Integration).
      enum class Integration
      {
        /// The Gauss points of the background cells.
        cell_gauss,
        /// The particles (stabilised nodal integration).
        particles
      };

      /// The names of the choices in the parameter file.
      static const ChoiceNames<ParticlePlacement> &
      particle_placement_names();
      /// The names of the support shapes in the parameter file.
      static const ChoiceNames<SupportShape> &
      support_shape_names();
      /// The names of the integration choices in the parameter file.
      static const ChoiceNames<Integration> &
      integration_names();

      /// Support radius = factor x local particle spacing (doc/theory.md
      /// section 2.3).
      double support_factor = 2.0;
      /// The shape of the supports (EFG/Support shape).
      SupportShape support_shape = SupportShape::ellipsoid;
      /// Where the particles are (EFG/Particle placement).
      ParticlePlacement particle_placement = ParticlePlacement::mesh_vertices;
      /// Gauss points per direction on the background cells and faces.
      unsigned int quadrature_order = 2;
      /// Gauss points per direction on the boundary faces (0: Quadrature
      /// order).
      unsigned int face_quadrature_order = 0;
      /**
       * Where the explicit solver integrates the internal force: at the
       * Gauss points of the background cells or at the particles
       * (stabilised nodal integration: one point per particle, weight = its
       * volume).
       */
      Integration integration = Integration::particles;
      /**
       * Nodal integration: weight alpha of the penalty on the non-affine
       * part of the coefficients in each support, relative to the P-wave
       * modulus (0 = none).
       */
      double stabilisation_factor = 0.1;
      /// Nodal integration: the stabilisation sums over this many nearest
      /// particles of each support (0 = all).
      unsigned int stabilisation_neighbours = 12;
      /**
       * Smallest acceptable reciprocal condition number (1-norm estimate) of
       * the scaled MLS moment matrix; below it the fallback applies.
       */
      double conditioning_threshold = 1e-8;
      /**
       * Fallback 1: the supports of an ill-conditioned point are enlarged by
       * this factor. Ghost particles are exchanged for the enlarged supports.
       */
      double fallback_support_factor = 1.5;
      /// Remove particles behind traction-free surfaces (notch, cracks).
      bool visibility = true;
      /// Dimensionless Nitsche parameter beta: penalty beta E / h.
      double nitsche_penalty = 100;
      /// Relative residual at which the static CG solver stops.
      double solver_tolerance = 1e-10;
      /// Up to this many unknowns the static solver factorises (direct).
      unsigned int direct_solver_limit = 30000;

      /// The face quadrature order in use.
      unsigned int
      face_order() const
      {
        return face_quadrature_order > 0 ? face_quadrature_order :
                                           quadrature_order;
      }

      /// Declare subsection EFG in @p prm.
      static void
      declare(dealii::ParameterHandler &prm);

      /// Read the values from @p prm and validate them (throws InputError).
      void
      parse(dealii::ParameterHandler &prm);

      /// Throw an InputError naming the entry if a value is impossible.
      void
      validate() const;
    };
  } // namespace EFG
} // namespace meshfrac

#endif
