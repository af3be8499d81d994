#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <meshfrac/core/input_error.h>
#include <meshfrac/core/memory_usage.h>
#include <meshfrac/core/parameter_file.h>
#include <meshfrac/core/stop_signal.h>
#include <meshfrac/postprocess/csv_writer.h>
#include <meshfrac/postprocess/progress_reporter.h>
#include <meshfrac/time_integration/checkpoint.h>
#include <meshfrac/time_integration/explicit_loop.h>
#include <sstream>
#include <tuple>

namespace meshfrac
{
  namespace TimeIntegration
  {
    using namespace dealii;

    ExplicitLoopResult
    run_explicit_loop(ExplicitSystem             &system,
                      const ExplicitLoopSettings &settings,
                      const std::string          &directory,
                      const ExplicitLoopHooks    &hooks,
                      std::ostream               &out)
    {
      const MPI_Comm comm     = MPI_COMM_WORLD;
      const bool     root     = Utilities::MPI::this_mpi_process(comm) == 0;
      const double   end_time = settings.end_time;
      const auto    &dynamics = settings.dynamics;

      // A degenerate input (a cell edge or a wave speed many orders off)
      // asks for a run that never ends: bad input, not a run to wait for.
      const double first_step =
        dynamics.courant_factor * system.stable_time_step();
      const double max_steps = 1e9;
      require_input(end_time / first_step <= max_steps,
                    describe_entry("Solver/End time", end_time) +
                      " needs about " + format_number(end_time / first_step) +
                      " time steps of " + format_number(first_step) +
                      " s (Explicit dynamics/Courant factor x the stable "
                      "step of the mesh and the material), more than " +
                      format_number(max_steps));

      std::vector<std::string> columns = {"time",
                                          "step",
                                          "dt",
                                          "kinetic_energy",
                                          "internal_energy",
                                          "plastic_work",
                                          "external_work",
                                          "broken_bonds",
                                          "fragments",
                                          "energy_error",
                                          "stored_energy",
                                          "separation_energy",
                                          "energy_account_error"};
      columns.insert(columns.end(),
                     hooks.column_names.begin(),
                     hooks.column_names.end());
      Postprocess::CsvWriter   statistics(directory + "/statistics.csv",
                                        columns,
                                        comm);
      std::vector<std::string> gauge_columns = {"time"};
      if (hooks.gauges != nullptr)
        gauge_columns.insert(gauge_columns.end(),
                             hooks.gauges->names().begin(),
                             hooks.gauges->names().end());
      Postprocess::CsvWriter        gauge_file(directory + "/gauges.csv",
                                        gauge_columns,
                                        comm);
      Postprocess::ProgressReporter progress(out,
                                             root,
                                             end_time,
                                             dynamics.progress_interval);

      CentralDifference::Settings integrator_settings;
      integrator_settings.end_time           = end_time;
      integrator_settings.courant_factor     = dynamics.courant_factor;
      integrator_settings.energy_error_limit = dynamics.energy_error_limit;
      CentralDifference integrator(system, integrator_settings);

      double                   next_statistics = 0, next_output = 0;
      double                   last_output_time = -1, last_row_time = -1;
      const DistributedVector *velocity = nullptr;
      const EnergyBalance     *energy   = nullptr;
      // The integrator's energies with the state's at the last row.
      EnergyBalance balance;
      // The time and step size of the last step the observer saw.
      double last_time = 0, last_dt = 0;

      const auto write_row =
        [&](const double time, const unsigned int step, const double dt) {
          const SolverColumns solver =
            hooks.solver_columns ? hooks.solver_columns() : SolverColumns();
          AssertDimension(solver.values.size(), hooks.column_names.size());
          balance                 = *energy;
          balance.state           = system.state_energy();
          std::vector<double> row = {time,
                                     double(step),
                                     dt,
                                     balance.kinetic,
                                     balance.internal,
                                     balance.plastic,
                                     balance.external,
                                     solver.broken_bonds,
                                     solver.fragments,
                                     balance.relative_error(),
                                     balance.state.stored,
                                     balance.state.separation,
                                     balance.relative_account_error()};
          row.insert(row.end(), solver.values.begin(), solver.values.end());
          statistics.add_row(row);
          std::vector<double> gauge_row = {time};
          if (hooks.gauges != nullptr)
            for (const double e : hooks.gauges->hoop_strains())
              gauge_row.push_back(e);
          gauge_file.add_row(gauge_row);
          last_row_time = time;
        };
      double     output_time  = 0;
      const auto write_output = [&](const double time) {
        Timer output_timer;
        hooks.write_output(time, *velocity);
        output_timer.stop();
        output_time += output_timer.wall_time();
        last_output_time = time;
      };

      // The state that a checkpoint holds: the solver's, the system's, the
      // integrator's and the loop's own.
      const auto &checkpoint_settings = settings.checkpoints;
      double      next_checkpoint     = checkpoint_settings.interval;
      const auto  serialize           = [&](Archive &archive) {
        if (hooks.serialize)
          hooks.serialize(archive);
        system.serialize(archive);
        integrator.serialize(archive);
        archive.section("ExplicitLoop");
        archive &next_statistics &next_output &next_checkpoint &last_output_time
          &last_row_time &balance &statistics &gauge_file;
      };
      const Checkpoints checkpoints(directory, comm);
      if (const std::string &path = checkpoint_settings.resume_from;
          !path.empty())
        {
          checkpoints.read(path, serialize);
          if (root)
            out << "meshfrac: resumed from checkpoint " << path
                << " at t = " << integrator.time_reached() << " s, step "
                << integrator.n_steps() << '\n';
        }
      const StopSignal stop_signal;
      std::string      last_checkpoint;
      Timer            checkpoint_clock;
      // Has any rank been asked to stop, or is the wall-clock checkpoint
      // due? One reduction for both, every stop_check_interval steps (not
      // every step: it is a synchronisation of all ranks; the answer may
      // wait a few milliseconds).
      constexpr unsigned int stop_check_interval = 16;
      const auto             stop_and_wall_clock = [&]() {
        const double local[2] = {double(StopSignal::received()),
                                 checkpoint_clock.wall_time()};
        double       global[2];
        Utilities::MPI::max(ArrayView<const double>(local, 2),
                            comm,
                            ArrayView<double>(global, 2));
        return std::make_pair(int(global[0]), global[1]);
      };
      const auto write_checkpoint = [&](const double       time,
                                        const unsigned int step) {
        const std::string path =
          checkpoints.write(time, step, serialize, hooks.checkpoint_files);
        checkpoint_clock.restart();
        if (root)
          out << "meshfrac: checkpoint at t = " << time << " s, step " << step
              << ": " << path << '\n';
        return path;
      };

      const double memory_at_start =
        Utilities::MPI::max(resident_memory(), comm);
      Timer loop_timer(comm, true);
      try
        {
          integrator.run([&](const CentralDifference::StepInfo &info) {
            velocity  = &info.velocity;
            energy    = &info.energy;
            last_time = info.time;
            last_dt   = info.time_step;
            if (hooks.after_step)
              hooks.after_step(info);
            const bool   last  = info.time >= end_time * (1 - 1e-12);
            const double slack = 1e-9 * end_time;
            if (info.time >= next_statistics - slack || last)
              {
                write_row(info.time, info.step, info.time_step);
                next_statistics = info.time + dynamics.statistics_interval;
              }
            if (info.step == 0 || last ||
                (dynamics.output_interval > 0 &&
                 info.time >= next_output - slack))
              {
                write_output(info.time);
                next_output = info.time + dynamics.output_interval;
              }
            progress.report(info.step,
                            info.time,
                            info.time_step,
                            info.energy.relative_error(),
                            last);
            int    signal     = 0;
            double wall_clock = 0;
            if (info.step % stop_check_interval == 0)
              std::tie(signal, wall_clock) = stop_and_wall_clock();
            const bool due =
              !last && ((checkpoint_settings.interval > 0 &&
                         info.time >= next_checkpoint - slack) ||
                        (checkpoint_settings.wall_time > 0 &&
                         wall_clock >= checkpoint_settings.wall_time));
            if (hooks.serialize && (due || signal != 0))
              {
                // The next one first: the checkpoint holds it.
                if (checkpoint_settings.interval > 0)
                  while (next_checkpoint <= info.time + slack)
                    next_checkpoint += checkpoint_settings.interval;
                last_checkpoint = write_checkpoint(info.time, info.step);
              }
            if (signal != 0)
              {
                std::ostringstream message;
                message << "stopped by " << StopSignal::name(signal)
                        << " at t = " << info.time << " s (step " << info.step
                        << "); "
                        << (hooks.serialize ?
                              "checkpoint " + last_checkpoint +
                                "; go on with: meshfrac --resume " + directory :
                              "this solver writes no checkpoints");
                throw std::runtime_error(message.str());
              }
          });
        }
      catch (const std::exception &)
        {
          // The instability guard, or a stop signal: a final row and output
          // of the state at which the run stopped, then the diagnostic. The
          // guard throws after a step that the observer has not seen: the
          // integrator's time and step are that state's.
          if (energy != nullptr)
            {
              const double time = integrator.time_reached();
              const double dt   = time > last_time ? time - last_time : last_dt;
              if (last_row_time != time)
                write_row(time, integrator.n_steps(), dt);
              if (last_output_time != time)
                write_output(time);
            }
          throw;
        }
      loop_timer.stop();
      return {integrator.n_steps(),
              last_time,
              balance,
              loop_timer.wall_time(),
              Utilities::MPI::max(output_time, comm),
              memory_at_start,
              Utilities::MPI::max(resident_memory(), comm)};
    }



    void
    add_explicit_summary(Postprocess::RunSummary  &summary,
                         const ExplicitLoopResult &result,
                         const double              n_particles)
    {
      const double wall   = result.wall_time;
      summary.analysis    = "explicit dynamics";
      summary.n_mpi_ranks = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
      summary.steps       = result.steps;
      summary.end_time    = result.end_time;
      summary.energies    = {result.energy.kinetic,
                             result.energy.internal,
                             result.energy.plastic,
                             result.energy.external,
                             result.energy.relative_error(),
                             result.energy.state.stored,
                             result.energy.state.separation,
                             result.energy.relative_account_error()};
      summary.wall_time_s = wall;
      summary.particle_steps_per_second =
        wall > 0 ? n_particles * result.steps / wall : 0.;
      summary.time_output_s = result.output_time;
      Postprocess::RunSummary::Memory memory;
      memory.loop_start_max = result.memory_at_start;
      memory.loop_end_max   = result.memory_at_end;
      summary.memory        = memory;
    }
  } // namespace TimeIntegration
} // namespace meshfrac
