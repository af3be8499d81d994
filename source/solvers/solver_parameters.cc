#include <meshfrac/solvers/solver_parameters.h>

namespace meshfrac
{
  namespace Solvers
  {
    void
    SolverParameters::declare(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      prm.enter_subsection("Solver");
      {
        prm.declare_entry(
          "Method",
          "EFG",
          Selection("EFG|Mindlin shell"),
          "Discretisation: element-free Galerkin on the solid tube, or "
          "the Reissner-Mindlin shell finite-element reference on its "
          "mid-surface.");
        prm.declare_entry(
          "Analysis",
          "explicit dynamics",
          Selection("explicit dynamics|static"),
          "Explicit central-difference dynamics, or a static linear "
          "analysis (for verification).");
        prm.declare_entry(
          "End time",
          "3e-4",
          Double(0),
          "End of the simulated time [s]. 0 builds the background mesh, "
          "writes it and the summary, and stops.");
      }
      prm.leave_subsection();
    }



    void
    SolverParameters::parse(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Solver");
      {
        method   = prm.get("Method");
        analysis = prm.get("Analysis");
        end_time = prm.get_double("End time");
      }
      prm.leave_subsection();
    }



    void
    BoundaryConditionParameters::declare(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Boundary conditions");
      prm.declare_entry(
        "Axial constraint",
        "free",
        dealii::Patterns::Selection("free|fixed ends"),
        "free: both tube ends are traction free; fixed ends: the "
        "axial displacement is zero on both end faces, through the "
        "wall thickness (the Mindlin shell holds the mid-surface's "
        "axial displacement and the rotation about the hoop "
        "direction); radial and hoop motion stay free (the "
        "experiment's flanges).");
      prm.leave_subsection();
    }



    void
    BoundaryConditionParameters::parse(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Boundary conditions");
      axial_constraint = prm.get("Axial constraint");
      prm.leave_subsection();
    }
  } // namespace Solvers
} // namespace meshfrac
