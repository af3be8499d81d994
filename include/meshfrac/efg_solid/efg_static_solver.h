#ifndef meshfrac_solvers_efg_static_h
#define meshfrac_solvers_efg_static_h

#include <array>
#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <functional>
#include <memory>
#include <meshfrac/efg/efg_parameters.h>
#include <meshfrac/efg/efg_values.h>
#include <meshfrac/efg/neighbour_search.h>
#include <meshfrac/efg/particle_set.h>
#include <meshfrac/efg/shape_table.h>
#include <meshfrac/efg/visibility.h>
#include <string>
#include <vector>

namespace meshfrac
{
  namespace EFGSolid
  {
    /// What a static EFG solve did.
    struct EFGStaticReport
    {
      /// "CG + ML AMG" or "direct (Amesos KLU)".
      std::string solver;
      /// Iterations of CG (1 for the direct solver).
      unsigned int iterations = 0;
      /// Final residual |f - K u| / |f| (f the equilibrated load).
      double relative_residual = 0;
      /// Rigid-body modes left free by the boundary conditions (0..6).
      unsigned int n_free_rigid_modes = 0;
      /**
       * Particles that no quadrature point sees (inside a void, e.g. a
       * notch slot that the mesh does not cut out): they carry no stiffness
       * and are held at zero.
       */
      unsigned int n_unseen_particles = 0;
      /// |part of the load vector along free rigid modes| / |load vector|.
      double             load_imbalance      = 0;
      /// Number of particles on all ranks.
      unsigned long long n_particles         = 0;
      /// Number of cell quadrature points on all ranks.
      unsigned long long n_quadrature_points = 0;
      /// Sum of the cell quadrature weights JxW.
      double material_volume = 0;
      /// Average number of particles in a cell quadrature point's support.
      double average_support            = 0;
      /// Bytes of shape data and geometry per cell quadrature point (average
      /// over all ranks).
      double bytes_per_quadrature_point = 0;
    };

    /// Error norms against an exact solution.
    struct ErrorNorms
    {
      /// || u_h - u ||_L2
      double l2 = 0;
      /// sqrt( int (eps_h - eps) : C : (eps_h - eps) )
      double energy = 0;
    };

    /**
     * Static linear elasticity (isotropic, small strain) with the EFG
     * method on a background mesh: MLS shape functions from the EFG layer,
     * stiffness in a Trilinos sparse matrix over the particle degrees of
     * freedom, solved directly (MUMPS) up to EFG/Direct solver limit
     * unknowns, else by CG preconditioned by AMG (Trilinos ML, the six
     * rigid-body modes as near-null space); a solve that ends above
     * EFG/Solver tolerance throws.
     *
     * Boundary conditions on boundary ids of the background mesh:
     * - prescribed displacement components by the symmetric Nitsche method
     *   (consistent, hence optimal convergence although the MLS functions
     *   are not interpolating), penalty beta E / h with beta = EFG/Nitsche
     *   penalty and h = |cell| / |face| the extent of the face's cell
     *   normal to it;
     * - tractions t(x, n) (a pressure p is t = -p n).
     *
     * Rigid-body modes that the prescribed components leave free (the null
     * space of int_{Gamma_D} (P r_k).(P r_l) dA over the six rigid fields r_k)
     * are removed without disturbing the solution: the load vector is
     * projected orthogonal to them, as many coefficient components as there
     * are free modes (chosen by pivoted QR at three far-apart particles) are
     * fixed - a statically determinate support, which carries no reaction
     * under an equilibrated load - and the free-mode component of the
     * coefficients is projected out after the solve.
     *
     * Usage: construct, optionally modify particles() (a perturbed cloud)
     * and visibility() (the notch), add conditions, solve(), then evaluate.
     * Collective over the triangulation's communicator.
     */
    class EFGStaticSolver
    {
    public:
      /// The space dimension.
      static constexpr int dim = 3;
      /// A vector field of the position (displacement, body force).
      using VectorFunction =
        std::function<dealii::Tensor<1, dim>(const dealii::Point<dim> &)>;
      /// A traction of the position and the outward unit @p normal.
      using TractionFunction = std::function<
        dealii::Tensor<1, dim>(const dealii::Point<dim> &,
                               const dealii::Tensor<1, dim> &normal)>;
      /// A tensor field of the position (a displacement gradient).
      using GradientFunction =
        std::function<dealii::Tensor<2, dim>(const dealii::Point<dim> &)>;

      /**
       * Particles are placed on @p tria (which must outlive the solver) as
       * @p parameters say; E and nu are the elastic constants.
       */
      EFGStaticSolver(
        const dealii::parallel::distributed::Triangulation<dim> &tria,
        const EFG::EFGParameters                                &parameters,
        double                                                   youngs_modulus,
        double poissons_ratio);

      ~EFGStaticSolver();

      /// The particles (modifiable before solve()).
      EFG::ParticleSet<dim> &
      particles()
      {
        return particle_set;
      }

      /// The particles.
      const EFG::ParticleSet<dim> &
      particles() const
      {
        return particle_set;
      }

      /// The traction-free obstacles (used if EFG/Visibility is on).
      EFG::Visibility<dim> &
      visibility()
      {
        return obstacles;
      }

      /// Prescribe the components marked in @p components on @p boundary.
      void
      add_dirichlet(dealii::types::boundary_id   boundary,
                    const std::array<bool, dim> &components,
                    const VectorFunction        &value);

      /// Apply a traction on @p boundary.
      void
      add_traction(dealii::types::boundary_id boundary,
                   const TractionFunction    &traction);

      /// Apply the body force @p force per unit volume [N/m^3].
      void
      set_body_force(const VectorFunction &force);

      /// Build the shape data, assemble, solve.
      EFGStaticReport
      solve();

      /// The cell shape table (after solve()).
      const EFG::ShapeTable<dim> &
      cell_table() const
      {
        return cells;
      }

      /// The MLS coefficients (with ghost values) after solve().
      const dealii::TrilinosWrappers::MPI::Vector &
      coefficients() const
      {
        return ghosted_solution;
      }

      /**
       * u_h and Grad u_h at @p points, which must lie in this rank's region
       * (e.g. its owned particles). Not collective.
       */
      void
      evaluate_local(const std::vector<dealii::Point<dim>> &points,
                     std::vector<dealii::Tensor<1, dim>>   &values,
                     std::vector<dealii::Tensor<2, dim>>   &gradients) const;

      /**
       * u_h and Grad u_h at arbitrary points of the material, on every rank
       * (each point is evaluated by the lowest rank that owns a cell
       * containing it; a point outside the mesh throws, on all ranks).
       * Collective.
       */
      void
      evaluate(const std::vector<dealii::Point<dim>> &points,
               std::vector<dealii::Tensor<1, dim>>   &values,
               std::vector<dealii::Tensor<2, dim>>   &gradients) const;

      /**
       * Errors against u and Grad u, integrated with Gauss quadrature of
       * @p order points per direction on the cells (independent of the
       * solver's quadrature). Collective.
       */
      ErrorNorms
      compute_errors(const VectorFunction   &u,
                     const GradientFunction &grad_u,
                     unsigned int            order) const;

      /// Cauchy stress of the displacement gradient @p grad_u.
      dealii::SymmetricTensor<2, dim>
      stress(const dealii::Tensor<2, dim> &grad_u) const;

    private:
      struct DirichletCondition
      {
        std::array<bool, dim> components;
        VectorFunction        value;
      };

      struct LocalSystem;

      /**
       * Assemble the stiffness matrix (with the Nitsche terms of the
       * prescribed components) and the load vector @p rhs (body force,
       * tractions, Nitsche terms of the prescribed values), cell by cell and
       * boundary face by boundary face.
       */
      void
      assemble(dealii::TrilinosWrappers::MPI::Vector &rhs);

      /// The sparsity pattern of the cells' and the prescribed faces'
      /// couplings (and every owned diagonal), and the matrix on it.
      void
      initialize_matrix(EFG::EFGValues<dim> &cell_values,
                        EFG::EFGValues<dim> &face_values);

      /// The degrees of freedom of the particles of the group of @p values.
      void
      group_dofs(const EFG::EFGValues<dim>                    &values,
                 std::vector<dealii::types::global_dof_index> &dofs) const;

      /// Zero @p local for the group of @p values (its dofs, sizes).
      void
      start_local_system(const EFG::EFGValues<dim> &values,
                         LocalSystem               &local) const;

      /// Component @p i of the traction on a surface with normal @p n of the
      /// displacement N e_j with Grad N = @p grad.
      double
      traction_of(const dealii::Tensor<1, dim> &grad,
                  unsigned int                  j,
                  const dealii::Tensor<1, dim> &n,
                  unsigned int                  i) const;

      /// The stiffness and body force of the cell of @p cell_values.
      void
      assemble_cell(const EFG::EFGValues<dim> &cell_values,
                    LocalSystem               &local) const;

      /**
       * The boundary terms of the face of @p face_values: the load of
       * @p traction and the Nitsche terms of @p prescribed (either may be
       * null), with the Nitsche penalty @p penalty.
       */
      void
      assemble_face(const EFG::EFGValues<dim> &face_values,
                    const TractionFunction    *traction,
                    const DirichletCondition  *prescribed,
                    double                     penalty,
                    LocalSystem               &local) const;

      /**
       * The symmetric Nitsche terms of the components @p mask prescribed to
       * @p g at a face point with support @p s, weight @p JxW and normal
       * @p n, penalty @p penalty.
       */
      void
      add_nitsche_terms(const EFG::PointSupport<dim> &s,
                        double                        JxW,
                        const dealii::Tensor<1, dim> &n,
                        const std::array<bool, dim>  &mask,
                        const dealii::Tensor<1, dim> &g,
                        double                        penalty,
                        LocalSystem                  &local) const;

      /// u_h and Grad u_h at point @p q of @p values.
      void
      interpolate(const EFG::EFGValues<dim> &values,
                  unsigned int               q,
                  dealii::Tensor<1, dim>    &u,
                  dealii::Tensor<2, dim>    &grad_u) const;

      /**
       * Give every particle that no quadrature point sees a diagonal entry
       * (the mean diagonal), so that the matrix stays regular and ML's
       * parallel maps have a column for each owned unknown (Aztec aborts
       * with "AZ_extract_comm_info: Received elements must be stored after
       * all local elements" otherwise); their coefficients come out zero and
       * do not affect u_h anywhere. Returns their number on all ranks.
       * Collective.
       */
      unsigned int
      decouple_unseen_particles();

      /**
       * Solve K u = @p rhs: with the direct solver (Amesos MUMPS, or KLU)
       * up to EFG/Direct solver limit unknowns, otherwise with CG
       * preconditioned by initialize_amg(). Fills the solver entries of
       * @p report; throws a one-line std::runtime_error if the relative
       * residual |rhs - K u| / |rhs| exceeds EFG/Solver tolerance.
       */
      void
      solve_linear_system(const dealii::TrilinosWrappers::MPI::Vector &rhs,
                          dealii::TrilinosWrappers::MPI::Vector       &solution,
                          EFGStaticReport &report) const;

      /// Trilinos ML for the matrix, set up for elasticity on particles.
      void
      initialize_amg(dealii::TrilinosWrappers::PreconditionAMG &amg) const;

      /// Centre and diagonal of the bounding box of all particles.
      std::pair<dealii::Point<dim>, double>
      cloud_frame() const;

      /// The free rigid modes as orthonormal coefficient vectors; fixes one
      /// coefficient component per mode in constraints.
      std::vector<dealii::TrilinosWrappers::MPI::Vector>
      free_rigid_modes();

      const dealii::parallel::distributed::Triangulation<dim> &tria;
      const EFG::EFGParameters                                 parameters;
      const double                                             youngs_modulus;
      const double                                             lambda;
      const double                                             mu;

      EFG::ParticleSet<dim>                                    particle_set;
      EFG::Visibility<dim>                                     obstacles;
      std::unique_ptr<EFG::NeighbourSearch<dim>>               search;
      EFG::ShapeTable<dim>                                     cells;
      EFG::ShapeTable<dim>                                     faces;
      std::map<dealii::types::boundary_id, DirichletCondition> dirichlet;
      std::map<dealii::types::boundary_id, TractionFunction>   tractions;
      VectorFunction                                           body_force;

      dealii::AffineConstraints<double>      constraints;
      dealii::TrilinosWrappers::SparseMatrix matrix;
      dealii::TrilinosWrappers::MPI::Vector  ghosted_solution;
    };
  } // namespace EFGSolid
} // namespace meshfrac

#endif
