#include <meshfrac/application/parameters.h>
#include <cmath>
#include <meshfrac/core/input_error.h>
#include <meshfrac/core/parameter_file.h>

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
    require_gauges_outside_notch();
    efg.parse(prm);
    explicit_dynamics.parse(prm);
  }



  void
  Parameters::require_gauges_outside_notch() const
  {
    // A gauge reads the mid-wall point; a notch deeper than half the wall
    // cuts that point away where it crosses the slot (angle 0, the slot's
    // width across, its length along the axis).
    const double mid_radius =
      geometry.outer_radius() - 0.5 * geometry.wall_thickness;
    if (geometry.notch_length == 0 ||
        geometry.notch_depth < 0.5 * geometry.wall_thickness)
      return;
    for (const Postprocess::GaugePoint &gauge : output.gauge_points)
      {
        const double angle = gauge.angle_degrees * M_PI / 180;
        require_input(
          std::abs(gauge.axial_position - geometry.notch_axial_position) >
              0.5 * geometry.notch_length ||
            std::cos(angle) < 0 ||
            std::abs(mid_radius * std::sin(angle)) >
              0.5 * geometry.notch_width,
          "Output/Gauge points: gauge '" + gauge.name + "' at x = " +
            format_number(gauge.axial_position) + ", angle " +
            format_number(gauge.angle_degrees) +
            " deg lies in the notch (its mid-wall point is cut away: "
            "Geometry/Notch depth is more than half the wall)");
      }
  }
} // namespace meshfrac
