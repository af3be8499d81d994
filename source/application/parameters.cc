#include <meshfrac/application/parameters.h>
#include <meshfrac/core/input_error.h>

namespace meshfrac
{
  void
  Parameters::declare(dealii::ParameterHandler &prm)
  {
    prm.declare_entry(
      "Output directory",
      "output/short_notch",
      dealii::Patterns::Anything(),
      "Directory for all output of the run (created if needed): "
      "summary.json, statistics.csv, gauges.csv, solution.pvd, mesh "
      "files and parameters.prm.");
    Geometry::GeometryParameters::declare(prm);
    SolverParameters::declare(prm);
    Material::MaterialParameters::declare(prm);
    Loading::LoadingParameters::declare(prm);
    BoundaryConditionParameters::declare(prm);
    Fracture::FractureParameters::declare(prm);
    Postprocess::OutputParameters::declare(prm);
    EFG::EFGParameters::declare(prm);
    TimeIntegration::ExplicitDynamicsParameters::declare(prm);
  }



  void
  Parameters::parse(dealii::ParameterHandler &prm)
  {
    output_directory = prm.get("Output directory");
    require_input(!output_directory.empty(),
                  "Output directory must not be empty");
    geometry.parse(prm);
    solver.parse(prm);
    material.parse(prm);
    loading.parse(prm);
    boundary_conditions.parse(prm);
    fracture.parse(prm);
    output.parse(prm);
    output.validate(geometry.tube_length);
    efg.parse(prm);
    explicit_dynamics.parse(prm);
  }
} // namespace meshfrac
