#ifndef meshfrac_loading_loading_parameters_h
#define meshfrac_loading_loading_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <meshfrac/core/choice.h>
#include <meshfrac/loading/gas_parameters.h>
#include <string>

namespace meshfrac
{
  namespace Loading
  {
    /**
     * Subsection Loading: the pressure on the inner surface of the tube.
     * Axial positions are measured from the ignition end (x = 0) of the
     * tube. The gas description (subsection Loading/Gas) is shared by the
     * Taylor wave, which is computed from it, and the pressure table, whose
     * recorded gas must agree with it.
     */
    struct LoadingParameters
    {
      /// The wall pressure (Loading/Model).
      enum class Model
      {
        /// A uniform pressure, ramped up over ramp_time.
        constant_pressure,
        /// The closed-form Taylor-Zeldovich wave of the detonation.
        taylor_wave,
        /// A p(x, t) table (of meshfrac-detonation).
        pressure_table
      };

      /// The names of the choices in the parameter file.
      static const ChoiceNames<Model> &
      model_names();

      /// The tube's end at x = Geometry/Tube length, for the Taylor wave
      /// (Loading/Far end).
      enum class FarEnd
      {
        /// No end: the wave of an infinitely long tube.
        open,
        /// A rigid wall that reflects the detonation
        /// (ReflectedTaylorWavePressure).
        closed
      };

      /// The names of the far-end choices in the parameter file.
      static const ChoiceNames<FarEnd> &
      far_end_names();

      /// Does the gas leave through the cracks (Loading/Venting)?
      enum class Venting
      {
        /// No: the load ignores the openings of the wall.
        none,
        /// Yes: the opened area of the through cracks vents the gas of
        /// the closed tube's run (ReflectedTaylorWavePressure).
        through_cracks
      };

      /// The names of the venting choices in the parameter file.
      static const ChoiceNames<Venting> &
      venting_names();

      /// The wall pressure model (Loading/Model).
      Model  model     = Model::taylor_wave;
      /// The constant pressure [Pa] (Model = constant pressure).
      double pressure  = 0;
      /// The constant pressure grows linearly from 0 to its value over this
      /// time [s]; 0: suddenly applied.
      double ramp_time = 0;
      /// The far end of the tube of the Taylor wave (Loading/Far end).
      FarEnd far_end = FarEnd::open;
      /// Venting through the cracks (Loading/Venting).
      Venting venting = Venting::none;
      /// The discharge coefficient C_d of the cracks' openings.
      double discharge_coefficient = 0.8;
      /// Pressure outside the tube, subtracted from the gas pressure of the
      /// Taylor wave and of the table [Pa].
      double outside_pressure = 0;
      /// The p(x, t) file of Model = pressure table.
      std::string table_file;
      /// The table's axial coordinate of the tube's ignition end x = 0 [m].
      double table_axial_origin = 0;
      /// Radial velocity of the tube at t = 0 [m/s].
      double initial_radial_velocity = 0;
      /// Subsection Loading/Gas.
      GasParameters gas;

      /// Declare subsection Loading in @p prm.
      static void
      declare(dealii::ParameterHandler &prm);

      /// Read the values from @p prm and validate them (throws InputError).
      void
      parse(dealii::ParameterHandler &prm);
    };
  } // namespace Loading
} // namespace meshfrac

#endif
