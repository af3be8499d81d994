#include <deal.II/base/utilities.h>
#include <meshfrac/core/input_error.h>
#include <meshfrac/core/parameter_file.h>
#include <meshfrac/loading/detonation_parameters.h>

namespace meshfrac
{
  namespace Loading
  {
    void
    DetonationParameters::declare(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      prm.declare_entry(
        "Output directory",
        "output/detonation",
        Anything(),
        "Directory for the output (created if needed): summary.json, "
        "pressure_history.txt (the table of Loading/Model = pressure "
        "table), front.csv, parameters.prm and the PNG plots.");
      GasParameters::declare(prm);
      prm.enter_subsection("Tube");
      {
        prm.declare_entry(
          "Length",
          "0.914",
          Double(0),
          "Length of the rigid tube [m], closed at both ends; the gas is "
          "ignited at x = 0.");
      }
      prm.leave_subsection();
      prm.enter_subsection("Numerics");
      {
        prm.declare_entry(
          "Number of cells",
          "1828",
          Integer(2),
          "Finite volumes along the tube (1828 = 0.5 mm cells for the "
          "0.914 m tube: the validation resolution).");
        prm.declare_entry("CFL number",
                          "0.5",
                          Double(0, 1),
                          "dt = CFL dx / max(|u| + c).");
        prm.declare_entry(
          "Limiter",
          "van Leer",
          Selection("minmod|van Leer|monotonized central"),
          "Slope limiter of the MUSCL reconstruction of (rho, u, p, Y).");
        prm.declare_entry("Time integrator",
                          "SSP-RK3",
                          Selection("SSP-RK2|SSP-RK3"),
                          "Strong-stability-preserving Runge-Kutta scheme.");
        prm.declare_entry("End time", "1e-3", Double(0), "Simulated time [s].");
      }
      prm.leave_subsection();
      prm.enter_subsection("Reaction");
      {
        prm.declare_entry(
          "Model",
          "programmed burn",
          Selection("programmed burn|Arrhenius"),
          "programmed burn: the reactants burn on a front that moves at "
          "U_CJ from x = 0 (resolution independent; the validation runs). "
          "Arrhenius: one-step kinetics Psi = -k rho Y exp(-Ea rho / p), "
          "ignited by a burnt driver at the CJ state; needs a grid that "
          "resolves the reaction zone.");
        prm.declare_entry("Burn width",
                          "4",
                          Double(1),
                          "Programmed burn: width of the burn zone in cells.");
        prm.declare_entry("Pre-exponential factor",
                          "1e9",
                          Double(0),
                          "Arrhenius: k [1/s].");
        prm.declare_entry("Activation energy",
                          "3e6",
                          Double(0),
                          "Arrhenius: Ea [J/kg] (Ea rho / p = Ea / (R T)).");
        prm.declare_entry(
          "Ignition length",
          "0.002",
          Double(0),
          "Arrhenius: length [m] of the driver of products at the CJ "
          "pressure and temperature, at rest, at the closed end x = 0.");
      }
      prm.leave_subsection();
      prm.enter_subsection("Output");
      {
        prm.declare_entry(
          "Station spacing",
          "0.005",
          Double(0),
          "Spacing [m] of the wall-pressure stations of the table, from "
          "x = 0; the last station is at the far end.");
        prm.declare_entry("Output interval",
                          "1e-6",
                          Double(0),
                          "Time between the rows of the pressure table [s].");
        prm.declare_entry(
          "Plot stations",
          "0.1, 0.3, 0.457, 0.7, 0.9",
          List(Double(0)),
          "Axial positions [m] whose p(t) is plotted in pressure.png.");
        prm.declare_entry("Plot",
                          "true",
                          Bool(),
                          "Write pressure.png and front.png with "
                          "scripts/plot_detonation.py.");
        prm.declare_entry(
          "Python",
          "/usr/bin/python3",
          Anything(),
          "The Python interpreter (with matplotlib) for the plots.");
        prm.declare_entry(
          "Progress interval",
          "10",
          Double(0),
          "Wall-clock seconds between progress lines (0 = none).");
      }
      prm.leave_subsection();
    }



    void
    DetonationParameters::parse(dealii::ParameterHandler &prm)
    {
      output_directory = prm.get("Output directory");
      require_input(!output_directory.empty(),
                    "Output directory must not be empty");
      gas.parse(prm, "Gas");
      prm.enter_subsection("Tube");
      euler.length = prm.get_double("Length");
      prm.leave_subsection();
      require_input(euler.length > 0,
                    describe_entry("Tube/Length", euler.length) +
                      " must be positive");

      prm.enter_subsection("Numerics");
      {
        euler.n_cells          = prm.get_integer("Number of cells");
        euler.cfl              = prm.get_double("CFL number");
        euler.limiter          = parse_limiter(prm.get("Limiter"));
        euler.third_order_time = prm.get("Time integrator") == "SSP-RK3";
        end_time               = prm.get_double("End time");
      }
      prm.leave_subsection();
      require_input(euler.cfl > 0,
                    describe_entry("Numerics/CFL number", euler.cfl) +
                      " must be positive");
      require_input(end_time > 0,
                    describe_entry("Numerics/End time", end_time) +
                      " must be positive");

      prm.enter_subsection("Reaction");
      {
        euler.reaction               = prm.get("Model") == "Arrhenius" ?
                                         ReactionModel::arrhenius :
                                         ReactionModel::programmed_burn;
        euler.burn_width             = prm.get_double("Burn width");
        euler.pre_exponential_factor = prm.get_double("Pre-exponential factor");
        euler.activation_energy      = prm.get_double("Activation energy");
        ignition_length              = prm.get_double("Ignition length");
      }
      prm.leave_subsection();
      if (euler.reaction == ReactionModel::arrhenius)
        {
          require_input(euler.pre_exponential_factor > 0,
                        describe_entry("Reaction/Pre-exponential factor",
                                       euler.pre_exponential_factor) +
                          " must be positive for Reaction/Model = Arrhenius");
          require_input(
            ignition_length >= euler.length / euler.n_cells &&
              ignition_length < euler.length,
            describe_entry("Reaction/Ignition length", ignition_length) +
              " must be at least one cell and shorter than Tube/Length");
        }

      prm.enter_subsection("Output");
      {
        station_spacing = prm.get_double("Station spacing");
        output_interval = prm.get_double("Output interval");
        plot_stations   = dealii::Utilities::string_to_double(
          dealii::Utilities::split_string_list(prm.get("Plot stations")));
        plot              = prm.get_bool("Plot");
        python            = prm.get("Python");
        progress_interval = prm.get_double("Progress interval");
      }
      prm.leave_subsection();
      require_input(station_spacing > 0 && station_spacing <= euler.length,
                    describe_entry("Output/Station spacing", station_spacing) +
                      " must be positive and at most Tube/Length");
      require_input(output_interval > 0 && output_interval <= end_time,
                    describe_entry("Output/Output interval", output_interval) +
                      " must be positive and at most Numerics/End time");
      for (const double x : plot_stations)
        require_input(x <= euler.length,
                      describe_entry("Output/Plot stations", x) +
                        " lies beyond Tube/Length = " +
                        format_number(euler.length));
    }
  } // namespace Loading
} // namespace meshfrac
