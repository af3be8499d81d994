#ifndef meshfrac_solvers_shell_static_h
#define meshfrac_solvers_shell_static_h

#include <array>
#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/vector.h>
#include <functional>
#include <map>
#include <meshfrac/shell/element_matrices.h>
#include <meshfrac/shell/shell_model.h>
#include <string>
#include <vector>

namespace meshfrac
{
  namespace Shell
  {
    /// What a static shell solve did.
    struct ShellStaticReport
    {
      /// Number of degrees of freedom.
      unsigned long long n_dofs             = 0;
      /// Number of active cells of the mid-surface mesh.
      unsigned long long n_cells            = 0;
      /// Number of constrained degrees of freedom.
      unsigned long long n_constrained_dofs = 0;
      /// Stiffness integration points (in-plane x through the thickness).
      unsigned long long n_quadrature_points = 0;
      /// The volume of the shell, integrated like the stiffness.
      double material_volume = 0;
      /// "direct (Amesos KLU)".
      std::string solver;
      /// |f - K u| / |f| of the constrained system.
      double relative_residual = 0;
      /// Total strain energy u.K u / 2.
      double strain_energy = 0;
    };

    /**
     * Static linear analysis with the Reissner-Mindlin shell (MITC4
     * degenerated-continuum elements, Shell::ShellModel) on a mid-surface
     * mesh: DoFHandler with FESystem(FE_Q<2,3>(1)^5) (u_x, u_y, u_z,
     * alpha, beta at every vertex), Trilinos sparse matrix, direct solve
     * (Amesos KLU). With a parallel::shared::Triangulation<2,3> each rank
     * assembles its own cells and owns their unknowns; any other
     * Triangulation<2,3> runs on one rank.
     *
     * Conditions apply at the vertices where a predicate holds: fix the
     * displacement along a direction (u . d = 0) or the rotation about an
     * axis (theta . a = 0, the rotation vector theta = alpha v1 + beta v2);
     * all conditions of a vertex are combined by
     * Shell::add_nodal_constraints(), so that e.g. two symmetry planes at a
     * corner both hold. Loads: per unit mid-surface area (Shell::SurfaceLoad)
     * and point forces at vertices.
     *
     * After solve() the solution is known on every rank (a copy of all
     * unknowns: the reference solver is meant for up to some 10^5
     * unknowns), and the evaluation functions are not collective.
     */
    class ShellStaticSolver
    {
    public:
      /// A condition on a vertex position.
      using Predicate = std::function<bool(const dealii::Point<3> &)>;
      /// A direction as a function of the vertex position.
      using DirectionFunction =
        std::function<dealii::Tensor<1, 3>(const dealii::Point<3> &)>;
      /// The active cells of the mid-surface mesh.
      using CellIterator = Shell::ShellModel::CellIterator;

      /// @p triangulation must outlive the solver.
      ShellStaticSolver(
        const dealii::Triangulation<2, 3>         &triangulation,
        const Shell::ShellSection                 &section,
        const Shell::ShellModel::DirectorFunction &director = {});

      /// u . d(X) = 0 at the vertices X where @p where holds.
      void
      fix_displacement(const Predicate &where, const DirectionFunction &d);

      /// u . @p direction = 0 at the vertices where @p where holds.
      void
      fix_displacement(const Predicate            &where,
                       const dealii::Tensor<1, 3> &direction);

      /// The rotation about @p axis(X) is 0 at the vertices X where @p where
      /// holds.
      void
      fix_rotation(const Predicate &where, const DirectionFunction &axis);

      /// The rotation about @p axis is 0 at the vertices where @p where holds.
      void
      fix_rotation(const Predicate &where, const dealii::Tensor<1, 3> &axis);

      /// A load per unit mid-surface area on all cells.
      void
      add_surface_load(const Shell::SurfaceLoad &load);

      /// A force at the vertex at @p point (throws if there is none).
      void
      add_point_load(const dealii::Point<3>     &point,
                     const dealii::Tensor<1, 3> &force);

      /// Assemble and solve. Collective.
      ShellStaticReport
      solve();

      /// The translation of the vertex at @p point (throws if there is none).
      dealii::Tensor<1, 3>
      vertex_displacement(const dealii::Point<3> &point) const;

      /**
       * The cell of the mid-surface whose element is closest to @p point
       * and the natural coordinates (r, s) of the closest point on it.
       */
      std::pair<CellIterator, dealii::Point<2>>
      locate(const dealii::Point<3> &point) const;

      /**
       * The displacement gradient Grad u at the point (r, s, t) of
       * @p cell's element (t = 0: the mid-surface).
       */
      dealii::Tensor<2, 3>
      displacement_gradient(const CellIterator     &cell,
                            const dealii::Point<2> &rs,
                            double                  t) const;

      /**
       * The Cauchy stress in the local frame of @p cell's element (e_3 along
       * the director) at (r, s, t).
       */
      dealii::SymmetricTensor<2, 3>
      local_stress(const CellIterator     &cell,
                   const dealii::Point<2> &rs,
                   double                  t) const;

      /**
       * Write solution.pvd (with solution_0000.pvtu and a .vtu per rank) to
       * @p directory: the nodal displacement and rotations, and per cell the
       * largest von Mises and max principal stress of the centre's fibre
       * (bottom, middle and top), with the trivial fields of a static elastic
       * state (velocity, equivalent plastic strain, damage: 0; temperature:
       * @p temperature), at @p time. Collective.
       */
      void
      write_solution(const std::string &directory,
                     double             time,
                     double             temperature) const;

      /// The degrees of freedom of the nodal unknowns (u_x, u_y, u_z, alpha,
      /// beta).
      const dealii::DoFHandler<2, 3> &
      get_dof_handler() const
      {
        return dof_handler;
      }

    private:
      /// A condition v . d(X) = 0 on the translation or the rotation
      /// vector v at the vertices X where @p where holds.
      struct Condition
      {
        Predicate         where;
        DirectionFunction direction;
      };

      /// The vertex at @p point; throws if none is within 1e-8 of the
      /// mesh's extent.
      unsigned int
      find_vertex(const dealii::Point<3> &point) const;

      /// Build the constraints of all conditions on the relevant unknowns.
      void
      make_constraints(const dealii::IndexSet &relevant);

      /// The unknowns of @p cell in ShellElement's order.
      std::vector<dealii::types::global_dof_index>
      element_dofs(const CellIterator &cell) const;

      /// The solution values of @p cell in ShellElement's order.
      Shell::ElementValues
      element_values(const CellIterator &cell) const;

      const dealii::Triangulation<2, 3> &triangulation;
      const Shell::ShellModel            model;
      const dealii::FESystem<2, 3>       fe;
      dealii::DoFHandler<2, 3>           dof_handler;
      /// ShellElement's index of each FESystem cell dof.
      std::vector<unsigned int>                    element_index;
      std::vector<Condition>                       displacement_conditions;
      std::vector<Condition>                       rotation_conditions;
      std::vector<Shell::SurfaceLoad>              surface_loads;
      std::map<unsigned int, dealii::Tensor<1, 3>> point_loads;
      dealii::AffineConstraints<double>            constraints;
      dealii::Vector<double>                       solution;
    };
  } // namespace Shell
} // namespace meshfrac

#endif
