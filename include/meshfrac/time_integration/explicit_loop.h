#ifndef meshfrac_solvers_explicit_run_h
#define meshfrac_solvers_explicit_run_h

#include <functional>
#include <meshfrac/postprocess/run_summary.h>
#include <meshfrac/postprocess/strain_gauges.h>
#include <meshfrac/time_integration/central_difference.h>
#include <meshfrac/time_integration/energy_balance.h>
#include <meshfrac/time_integration/explicit_dynamics_parameters.h>
#include <meshfrac/time_integration/explicit_system.h>
#include <ostream>
#include <string>
#include <vector>

namespace meshfrac
{
  namespace TimeIntegration
  {
    /// The solver's part of a statistics.csv row.
    struct SolverColumns
    {
      /** @var fragments
       * The contract's fracture column: the number of fragments. */
      /// The contract's fracture column: broken bonds (or eroded elements).
      double broken_bonds = 0, fragments = 1;
      /// The values of ExplicitLoopHooks::column_names, in their order.
      std::vector<double> values;
    };

    /// When a run writes checkpoints, and whether it resumes from one.
    struct CheckpointSettings
    {
      /// Simulated time between checkpoints [s] (0: none).
      double interval = 0;
      /// Wall-clock time between checkpoints [s] (0: none).
      double wall_time = 0;
      /// The checkpoint to go on from (Checkpoints::newest(); empty: a new
      /// run).
      std::string resume_from;
    };

    /// The settings of run_explicit_loop().
    struct ExplicitLoopSettings
    {
      /// The end of the simulated time [s].
      double end_time = 0;
      /// The time step and the output intervals.
      ExplicitDynamicsParameters dynamics;
      /// Checkpoints and restart.
      CheckpointSettings checkpoints;
    };

    /// What an explicit solver plugs into run_explicit_loop().
    struct ExplicitLoopHooks
    {
      /// After every step, before its output (fracture, erosion); may be
      /// empty. Collective.
      std::function<void(const CentralDifference::StepInfo &)> after_step;
      /// The names of the columns that the solver adds to statistics.csv
      /// after the loop's own (time ... energy_account_error).
      std::vector<std::string> column_names;
      /// The solver's part of a statistics row; may be empty (no fracture,
      /// no added columns). Collective.
      std::function<SolverColumns()> solver_columns;
      /// The strain gauges of gauges.csv (null: a time column only).
      const Postprocess::StrainGauges *gauges = nullptr;
      /// Write the solution output at a time, with the velocity.
      /// Collective.
      std::function<void(double, const DistributedVector &)> write_output;
      /// Write or read the solver's own state besides the system's (its
      /// records, output series, fracture) in a checkpoint; called before
      /// ExplicitSystem::serialize(). Empty: the solver writes no
      /// checkpoints. Collective.
      std::function<void(Archive &)> serialize;
      /// Write further files of a checkpoint (the triangulation) into the
      /// directory given. May be empty. Collective.
      std::function<void(const std::string &)> checkpoint_files;
    };

    /// The state at the end of run_explicit_loop().
    struct ExplicitLoopResult
    {
      /// Number of time steps taken.
      unsigned int steps = 0;
      /// The simulated time reached [s].
      double end_time = 0;
      /// The energies at the end, with the state's of the last row.
      EnergyBalance energy;
      /// Wall time of the time loop [s].
      double wall_time = 0;
      /// The part of wall_time spent writing the solution output (the
      /// largest over the ranks) [s].
      double output_time = 0;
      /** @var memory_at_end
       * The largest resident memory of a rank at the end of the loop
       * [bytes]. */
      /// The largest resident memory of a rank when the loop starts
      /// [bytes].
      double memory_at_start = 0, memory_at_end = 0;
    };

    /**
     * The time loop of the explicit solvers (EFG and Mindlin shell): the
     * central-difference integrator on @p system to the end time of
     * @p settings with its Explicit dynamics settings; rows of
     * statistics.csv (time, step, dt, kinetic_energy, internal_energy,
     * plastic_work, external_work, broken_bonds, fragments, energy_error,
     * stored_energy, separation_energy, energy_account_error (the
     * independent account, ExplicitSystem::state_energy()), then the
     * solver's columns) and gauges.csv in @p directory at every
     * Statistics interval and at the last step; the solution output at step 0,
     * every Output interval and the last step; progress lines on @p out. When
     * the integrator's instability guard stops the run, the state at which it
     * stopped gets a final row and output before the diagnostic is
     * rethrown. An end time that needs more than 10^9 steps of the first
     * step size (a degenerate mesh or material) is an InputError, thrown
     * before anything is written.
     *
     * Checkpoints (Checkpoints) are written every Checkpoint interval of
     * simulated time and every Checkpoint wall time of wall clock, each
     * announced by a line on @p out; with CheckpointSettings::resume_from
     * the run goes on from that one, appending to the csv files. On SIGTERM or
     * SIGINT (StopSignal) the run finishes its step, writes a checkpoint, a
     * final row and output, and throws a std::runtime_error that says how to
     * resume. Collective.
     */
    ExplicitLoopResult
    run_explicit_loop(ExplicitSystem             &system,
                      const ExplicitLoopSettings &settings,
                      const std::string          &directory,
                      const ExplicitLoopHooks    &hooks,
                      std::ostream               &out);

    /**
     * The summary of an explicit run: analysis, n_mpi_ranks, steps,
     * end_time, the energies and their error, wall_time_s,
     * particle_steps_per_second (@p n_particles x steps / wall time),
     * time_output_s (the solution output's share of the wall time) and the
     * loop's memory at its start and end.
     */
    void
    add_explicit_summary(Postprocess::RunSummary  &summary,
                         const ExplicitLoopResult &result,
                         double                    n_particles);
  } // namespace TimeIntegration
} // namespace meshfrac

#endif
