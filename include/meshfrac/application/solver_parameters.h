#ifndef meshfrac_solvers_solver_parameters_h
#define meshfrac_solvers_solver_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <meshfrac/core/choice.h>

namespace meshfrac
{
  /**
   * Subsection Solver: which discretisation, which analysis, how long.
   */
  struct SolverParameters
  {
    /// The discretisation (Solver/Method).
    enum class Method
    {
      /// Element-free Galerkin on the solid tube.
      efg,
      /// The Reissner-Mindlin shell on its mid-surface.
      mindlin_shell
    };

    /// The analysis (Solver/Analysis).
    enum class Analysis
    {
      /// Explicit central-difference dynamics.
      explicit_dynamics,
      /// Static linear elasticity.
      static_linear
    };

    /// The names of the choices in the parameter file.
    static const ChoiceNames<Method> &
    method_names();
    /// The names of the analyses in the parameter file.
    static const ChoiceNames<Analysis> &
    analysis_names();

    /// The discretisation (Solver/Method).
    Method   method   = Method::efg;
    /// The analysis (Solver/Analysis).
    Analysis analysis = Analysis::explicit_dynamics;
    /// End of the simulated time [s]; 0 = build the mesh, write it, stop.
    double end_time = 3e-4;

    /// Declare subsection Solver in @p prm.
    static void
    declare(dealii::ParameterHandler &prm);

    /// Read the values from @p prm.
    void
    parse(dealii::ParameterHandler &prm);

    /// True if the run only builds and writes the mesh (End time = 0).
    bool
    mesh_only() const
    {
      return end_time == 0;
    }
  };

  /**
   * Subsection Boundary conditions.
   */
  struct BoundaryConditionParameters
  {
    /// The axial support of the tube's ends (Axial constraint).
    enum class AxialConstraint
    {
      /// Traction-free ends.
      free,
      /// Zero axial displacement on both end faces.
      fixed_ends
    };

    /// The names of the choices in the parameter file.
    static const ChoiceNames<AxialConstraint> &
    axial_constraint_names();

    /// The axial support of the tube's ends (Boundary conditions/Axial
    /// constraint).
    AxialConstraint axial_constraint = AxialConstraint::free;

    /// Are the ends held axially?
    bool
    fixed_ends() const
    {
      return axial_constraint == AxialConstraint::fixed_ends;
    }


    /// Declare subsection Boundary conditions in @p prm.
    static void
    declare(dealii::ParameterHandler &prm);

    /// Read the values from @p prm.
    void
    parse(dealii::ParameterHandler &prm);
  };
} // namespace meshfrac

#endif
