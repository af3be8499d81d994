#ifndef meshfrac_solvers_solver_parameters_h
#define meshfrac_solvers_solver_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <string>

namespace meshfrac
{
  namespace Solvers
  {
    /**
     * Subsection Solver: which discretisation, which analysis, how long.
     */
    struct SolverParameters
    {
      /// "EFG" or "Mindlin shell".
      std::string method = "EFG";
      /// "explicit dynamics" or "static".
      std::string analysis = "explicit dynamics";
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
      /// "free" or "fixed ends".
      std::string axial_constraint = "free";

      /// Declare subsection Boundary conditions in @p prm.
      static void
      declare(dealii::ParameterHandler &prm);

      /// Read the values from @p prm.
      void
      parse(dealii::ParameterHandler &prm);
    };
  } // namespace Solvers
} // namespace meshfrac

#endif
