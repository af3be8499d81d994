#include <deal.II/base/utilities.h>
#include <meshfrac/core/input_error.h>
#include <meshfrac/core/parameter_file.h>
#include <meshfrac/postprocess/output_parameters.h>
#include <set>

namespace meshfrac
{
  namespace Postprocess
  {
    std::vector<GaugePoint>
    parse_gauge_points(const std::string &text)
    {
      std::vector<GaugePoint> gauges;
      std::set<std::string>   names;
      for (const std::string &item :
           dealii::Utilities::split_string_list(text, ','))
        {
          const std::vector<std::string> fields =
            dealii::Utilities::split_string_list(item, ':');
          const std::string where = "Output/Gauge points: item '" + item + "'";
          require_input(fields.size() == 3,
                        where +
                          " must read name:axial position:angle in degrees");
          GaugePoint gauge;
          gauge.name = fields[0];
          require_input(!gauge.name.empty() && names.insert(gauge.name).second,
                        where +
                          " needs a non-empty name that no other gauge has");
          try
            {
              gauge.axial_position =
                dealii::Utilities::string_to_double(fields[1]);
              gauge.angle_degrees =
                dealii::Utilities::string_to_double(fields[2]);
            }
          catch (...)
            {
              throw InputError(where +
                               ": axial position and angle must be numbers");
            }
          gauges.push_back(gauge);
        }
      return gauges;
    }



    void
    OutputParameters::declare(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Output");
      prm.declare_entry(
        "Gauge points",
        "",
        dealii::Patterns::Anything(),
        "Strain gauges, comma-separated, each name:axial position "
        "[m]:angle [degrees] (angle 0 is the notch). gauges.csv gets one "
        "column of true hoop strain per gauge, at mid-wall.");
      prm.declare_entry(
        "Checkpoint interval",
        "0",
        dealii::Patterns::Double(0),
        "Simulated time between checkpoints [s] of an explicit EFG run (0: "
        "none). A checkpoint holds the whole state of the run in "
        "OUTPUT_DIR/checkpoint-STEP (the last two are kept); `meshfrac "
        "--resume OUTPUT_DIR [--end-time T]` goes on from the newest one "
        "(to a new Solver/End time T).");
      prm.declare_entry("Checkpoint wall time",
                        "0",
                        dealii::Patterns::Double(0),
                        "Wall-clock time between checkpoints [minutes] (0: "
                        "none), for jobs that may be pre-empted.");
      prm.leave_subsection();
    }



    void
    OutputParameters::parse(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Output");
      gauge_points         = parse_gauge_points(prm.get("Gauge points"));
      checkpoint_interval  = prm.get_double("Checkpoint interval");
      checkpoint_wall_time = prm.get_double("Checkpoint wall time");
      prm.leave_subsection();
    }



    void
    OutputParameters::validate(const double tube_length) const
    {
      for (const GaugePoint &gauge : gauge_points)
        require_input(gauge.axial_position >= 0 &&
                        gauge.axial_position <= tube_length,
                      "Output/Gauge points: gauge '" + gauge.name +
                        "' at x = " + format_number(gauge.axial_position) +
                        " lies outside the tube [0, Geometry/Tube length = " +
                        format_number(tube_length) + "]");
    }
  } // namespace Postprocess
} // namespace meshfrac
