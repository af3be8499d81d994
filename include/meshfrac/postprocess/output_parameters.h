#ifndef meshfrac_postprocess_output_parameters_h
#define meshfrac_postprocess_output_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <string>
#include <vector>

namespace meshfrac
{
  namespace Postprocess
  {
    /**
     * A strain gauge: the true hoop strain is recorded at the mid-wall point
     * at this axial position and angle.
     */
    struct GaugePoint
    {
      /// The gauge's name (its column in gauges.csv).
      std::string name;
      /// Axial position [m], measured from the ignition end x = 0.
      double axial_position;
      /// Angle around the tube axis [degrees]; 0 is the notch.
      double angle_degrees;
    };

    /**
     * Subsection Output (the output directory itself is the top-level entry
     * "Output directory").
     */
    struct OutputParameters
    {
      /// The strain gauges (Output/Gauge points).
      std::vector<GaugePoint> gauge_points;
      /// Simulated time between checkpoints [s] (Output/Checkpoint
      /// interval; 0: none).
      double checkpoint_interval = 0;
      /// Wall-clock time between checkpoints [minutes] (Output/Checkpoint
      /// wall time; 0: none).
      double checkpoint_wall_time = 0;

      /// Declare subsection Output in @p prm.
      static void
      declare(dealii::ParameterHandler &prm);

      /// Read the values from @p prm (throws InputError on a malformed gauge).
      void
      parse(dealii::ParameterHandler &prm);

      /**
       * Throw an InputError if a gauge lies outside the tube of length
       * @p tube_length.
       */
      void
      validate(double tube_length) const;
    };

    /**
     * Parse "name:axial position:angle, ..." (the format of Output/Gauge
     * points) into gauges; throws InputError naming the bad item.
     */
    std::vector<GaugePoint>
    parse_gauge_points(const std::string &text);
  } // namespace Postprocess
} // namespace meshfrac

#endif
