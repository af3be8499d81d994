#include <meshfrac/core/input_error.h>
#include <meshfrac/loading/loading_parameters.h>

namespace meshfrac
{
  namespace Loading
  {
    const ChoiceNames<LoadingParameters::Model> &
    LoadingParameters::model_names()
    {
      static const ChoiceNames<Model> names{
        {"constant pressure", Model::constant_pressure},
        {"Taylor wave", Model::taylor_wave},
        {"pressure table", Model::pressure_table}};
      return names;
    }



    const ChoiceNames<LoadingParameters::FarEnd> &
    LoadingParameters::far_end_names()
    {
      static const ChoiceNames<FarEnd> names{{"open", FarEnd::open},
                                             {"closed", FarEnd::closed}};
      return names;
    }



    const ChoiceNames<LoadingParameters::Venting> &
    LoadingParameters::venting_names()
    {
      static const ChoiceNames<Venting> names{{"none", Venting::none},
                                              {"through cracks",
                                               Venting::through_cracks}};
      return names;
    }



    void
    LoadingParameters::declare(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      prm.enter_subsection("Loading");
      {
        prm.declare_entry(
          "Model",
          model_names().name(LoadingParameters().model),
          model_names().pattern(),
          "Wall pressure on the inner surface (a follower load): a "
          "uniform pressure, the closed-form Taylor-Zeldovich detonation "
          "wave ignited at x = 0 at t = 0 for the gas of subsection Gas, "
          "or a p(x, t) table written by meshfrac-detonation.");
        prm.declare_entry(
          "Far end",
          far_end_names().name(LoadingParameters().far_end),
          far_end_names().pattern(),
          "The tube's end at x = Geometry/Tube length for Model = Taylor "
          "wave: open, the wave of an infinitely long tube (no reflection); "
          "closed, a rigid wall: the wave and, once the front reaches it at "
          "Tube length / U_CJ, the shock it reflects, from two runs of the "
          "reactive Euler solver on 0.5 mm cells, in the closed tube and in "
          "a longer one (doc/theory.md section 5.5; identical to open until "
          "the front reaches the end).");
        prm.declare_entry(
          "Venting",
          venting_names().name(LoadingParameters().venting),
          venting_names().pattern(),
          "Does the gas leave through the cracks? none: the load ignores "
          "them; through cracks (Far end = closed, Solver/Method = EFG, "
          "Analysis = explicit dynamics, Fracture/Propagation = crack tip "
          "opening angle): the area the crack faces open (their jump across "
          "the crack line times its length) vents the closed tube's "
          "run of the reactive Euler solver as choked or subsonic nozzle "
          "outflow into Outside pressure, so that the rarefaction of the "
          "escaping gas unloads the wall near the cracks (doc/theory.md "
          "section 5.6).");
        prm.declare_entry(
          "Discharge coefficient",
          "0.8",
          Double(0, 1),
          "Venting: the ratio C_d of the actual to the ideal nozzle's mass "
          "flow through the cracks' opened area (sharp-edged slits at "
          "large pressure ratios: 0.8; doc/theory.md section 5.6).");
        prm.declare_entry(
          "Pressure",
          "0",
          Double(0),
          "Constant pressure [Pa] (Model = constant pressure).");
        prm.declare_entry(
          "Ramp time",
          "0",
          Double(0),
          "The constant pressure grows linearly from 0 to its value over "
          "this time [s]; 0 = suddenly applied.");
        prm.declare_entry(
          "Outside pressure",
          "0",
          Double(0),
          "Pressure outside the tube [Pa], subtracted from the gas "
          "pressure of Model = Taylor wave and pressure table (the load is "
          "the pressure difference across the wall). 0 = vacuum outside; "
          "the laboratory is 101325.");
        prm.declare_entry(
          "Table file",
          "",
          Anything(),
          "Wall-pressure history p(x, t) for Model = pressure table, in "
          "the format that meshfrac-detonation writes "
          "(pressure_history.txt; doc/detonation.md). Its stations must "
          "cover the tube and its times the run; its gas must be the gas "
          "of subsection Gas.");
        prm.declare_entry(
          "Table axial origin",
          "0",
          Double(),
          "Station position [m] in the table that corresponds to the "
          "tube's ignition end x = 0: the tube point x reads the table at "
          "x + origin (a tube mounted further down a longer detonation "
          "tube).");
        prm.declare_entry(
          "Initial radial velocity",
          "0",
          Double(),
          "Radial velocity [m/s] of the whole tube at t = 0 (outwards "
          "positive), e.g. for an expanding-ring fragmentation test; it "
          "counts as external work put in at t = 0.");
        GasParameters::declare(prm);
      }
      prm.leave_subsection();
    }



    void
    LoadingParameters::parse(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Loading");
      {
        model                   = model_names().parse(prm.get("Model"));
        far_end                 = far_end_names().parse(prm.get("Far end"));
        venting                 = venting_names().parse(prm.get("Venting"));
        discharge_coefficient   = prm.get_double("Discharge coefficient");
        pressure                = prm.get_double("Pressure");
        ramp_time               = prm.get_double("Ramp time");
        outside_pressure        = prm.get_double("Outside pressure");
        table_file              = prm.get("Table file");
        table_axial_origin      = prm.get_double("Table axial origin");
        initial_radial_velocity = prm.get_double("Initial radial velocity");
        gas.parse(prm, "Loading/Gas");
      }
      prm.leave_subsection();
      require_input(model != Model::pressure_table || !table_file.empty(),
                    "Loading/Table file must name a file for Loading/Model = "
                    "pressure table");
      require_input(far_end == FarEnd::open || model == Model::taylor_wave,
                    "Loading/Far end = closed is for Loading/Model = Taylor "
                    "wave (a pressure table holds the reflections of its own "
                    "tube)");
      require_input(venting == Venting::none || far_end == FarEnd::closed,
                    "Loading/Venting = through cracks needs Loading/Far end "
                    "= closed (the vented run is the closed tube's)");
    }
  } // namespace Loading
} // namespace meshfrac
