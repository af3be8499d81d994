#ifndef meshfrac_loading_detonation_run_h
#define meshfrac_loading_detonation_run_h

#include <deal.II/base/parameter_handler.h>
#include <functional>
#include <meshfrac/core/archive.h>
#include <meshfrac/loading/detonation_parameters.h>
#include <meshfrac/loading/pressure_table.h>
#include <meshfrac/loading/reactive_euler_solver.h>
#include <meshfrac/loading/two_gamma_gas.h>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace meshfrac
{
  namespace Loading
  {
    /**
     * What a detonation run computes: the CJ state, the wall-pressure table,
     * the front trajectory and the quantities measured on them.
     */
    struct DetonationResult
    {
      /// The Chapman-Jouguet state of the gas.
      CJState       cj;
      /// The wall pressure p(x, t) at the stations.
      PressureTable table;
      /// (time, front position) at the table's times until the front is
      /// within 5% of the far end. The front is the foremost point where the
      /// pressure crosses p1 + (P_CJ - p1) / 2 (linear between cells).
      std::vector<std::pair<double, double>> front;
      /// Least-squares slope of the front positions between 20% and 80% of
      /// the tube length (NaN if the front did not get there).
      double measured_front_speed;
      /// Mean pressure at the closed end x = 0 over 0.5 .. 1 L / U_CJ (the
      /// Taylor-Zeldovich plateau; NaN if the run ends earlier).
      double plateau_pressure;
      /// (final - initial) / initial of the total mass.
      double       mass_change;
      /// (final - initial) / initial of the total energy.
      double       energy_change;
      /// Number of time steps.
      unsigned int n_steps;
      /// Length of the finite volumes [m].
      double       cell_size;
      /// Wall time of the time loop [s].
      double wall_time;
    };



    /**
     * The reactive Euler run of @p parameters, row by row of its table: the
     * solver at t = 0 (programmed burn at U_CJ, or Arrhenius kinetics lit
     * by the driver section), advanced from one row time to the next
     * always the same way (steps of the stable size, the last one cut to
     * end on the row's time), so that two runs of the same parameters
     * agree to the last bit while nothing else changes them (venting).
     */
    class DetonationRows
    {
    public:
      /// The run of @p parameters (copied) at its first row, t = 0.
      explicit DetonationRows(const DetonationParameters &parameters);

      /// The solver, for its state and its openings.
      ReactiveEulerSolver &
      solver()
      {
        return euler;
      }

      /// The solver.
      const ReactiveEulerSolver &
      solver() const
      {
        return euler;
      }

      /// The CJ state of the gas.
      const CJState &
      cj() const
      {
        return cj_state;
      }

      /// The table's stations [m].
      const std::vector<double> &
      stations() const
      {
        return station_positions;
      }

      /// Number of rows after the first: the last is at the end time.
      unsigned int
      n_rows() const
      {
        return last_row;
      }

      /// The row that the solver has reached (0 at t = 0).
      unsigned int
      row() const
      {
        return current_row;
      }

      /// Advance to the next row's time; @p after_step (may be empty) runs
      /// after every step.
      void
      advance_to_next_row(const std::function<void()> &after_step = {});

      /// The wall pressures at the stations now [Pa].
      std::vector<double>
      wall_pressures() const;

      /// Write or read the state (a checkpoint).
      void
      serialize(Archive &archive);

    private:
      DetonationParameters parameters;
      CJState              cj_state;
      ReactiveEulerSolver  euler;
      std::vector<double>  station_positions;
      unsigned int         last_row;
      unsigned int         current_row = 0;
    };



    /**
     * Run the reactive Euler solver for @p parameters and record the wall
     * pressure at the stations every output interval; progress lines go to
     * @p progress (step, simulated time, wall time, estimated time left)
     * every Output/Progress interval seconds. Serial.
     */
    DetonationResult
    simulate_detonation(const DetonationParameters &parameters,
                        std::ostream               &progress);

    /// Declare the parameters of meshfrac-detonation.
    void
    declare_detonation_parameters(dealii::ParameterHandler &prm);

    /**
     * meshfrac-detonation's run (for run_program): parse @p prm, simulate on
     * MPI rank 0 and write to the output directory summary.json,
     * pressure_history.txt, front.csv, parameters.prm and the plots. Every
     * file is written to a temporary name first and renamed when complete;
     * a summary of an earlier run is removed before the run starts.
     */
    void
    run_detonation(dealii::ParameterHandler &prm, const std::string &filename);
  } // namespace Loading
} // namespace meshfrac

#endif
