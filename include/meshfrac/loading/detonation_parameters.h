#ifndef meshfrac_loading_detonation_parameters_h
#define meshfrac_loading_detonation_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <meshfrac/loading/gas_parameters.h>
#include <meshfrac/loading/reactive_euler_solver.h>
#include <string>
#include <vector>

namespace meshfrac
{
  namespace Loading
  {
    /**
     * All parameters of meshfrac-detonation: the gas, the tube, the
     * numerics of the reactive Euler solver, the reaction model and the
     * output.
     */
    struct DetonationParameters
    {
      /// Directory for the output (created if needed).
      std::string   output_directory = "output/detonation";
      /// Subsection Gas.
      GasParameters gas;
      /// Numerics and reaction (burn speed: set from the CJ state).
      EulerSettings euler;
      /// Simulated time [s].
      double        end_time = 1e-3;
      /// Arrhenius: length of the burnt CJ-state driver at x = 0 [m].
      double ignition_length = 0.002;
      /// Spacing of the pressure stations [m] (the last one is at the end).
      double station_spacing = 0.005;
      /// Time between rows of the pressure table [s].
      double output_interval = 1e-6;
      /// Stations of the p(t) plot [m].
      std::vector<double> plot_stations;
      /// Write the PNG plots (with scripts/plot_detonation.py)?
      bool                plot = true;
      /// The Python interpreter (with matplotlib) for the plots.
      std::string         python;
      /// Wall-clock seconds between progress lines.
      double progress_interval = 10;

      /// Declare every entry in @p prm.
      static void
      declare(dealii::ParameterHandler &prm);

      /// Read and validate every entry (throws InputError).
      void
      parse(dealii::ParameterHandler &prm);
    };
  } // namespace Loading
} // namespace meshfrac

#endif
