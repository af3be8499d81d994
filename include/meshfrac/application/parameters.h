#ifndef meshfrac_core_parameters_h
#define meshfrac_core_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <meshfrac/application/solver_parameters.h>
#include <meshfrac/efg/efg_parameters.h>
#include <meshfrac/fracture/fracture_parameters.h>
#include <meshfrac/geometry/geometry_parameters.h>
#include <meshfrac/loading/loading_parameters.h>
#include <meshfrac/material/material_parameters.h>
#include <meshfrac/postprocess/output_parameters.h>
#include <meshfrac/time_integration/explicit_dynamics_parameters.h>
#include <string>

namespace meshfrac
{
  /**
   * All parameters of a meshfrac run: one struct per subsection, each of
   * which declares and parses its own entries.
   */
  struct Parameters
  {
    /// Directory for all output of the run (created if needed).
    std::string                   output_directory = "output/short_notch";
    /// Subsection Geometry (with Geometry/Mesh).
    Geometry::GeometryParameters  geometry;
    /// Subsection Solver.
    SolverParameters              solver;
    /// Subsection Material.
    Material::MaterialParameters  material;
    /// Subsection Loading (with Loading/Gas).
    Loading::LoadingParameters    loading;
    /// Subsection Boundary conditions.
    BoundaryConditionParameters   boundary_conditions;
    /// Subsection Fracture.
    Fracture::FractureParameters  fracture;
    /// Subsection Output.
    Postprocess::OutputParameters output;
    /// Subsection EFG.
    EFG::EFGParameters            efg;
    /// Subsection Explicit dynamics.
    TimeIntegration::ExplicitDynamicsParameters explicit_dynamics;

    /// Declare every entry of meshfrac's parameter file in @p prm.
    static void
    declare(dealii::ParameterHandler &prm);

    /// Read all values from @p prm and validate them (throws InputError).
    void
    parse(dealii::ParameterHandler &prm);
  };
} // namespace meshfrac

#endif
