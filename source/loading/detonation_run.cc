#include <cmath>
#include <cstdlib>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <meshfrac/core/input_error.h>
#include <meshfrac/core/json_summary.h>
#include <meshfrac/core/mpi_tools.h>
#include <meshfrac/core/output_directory.h>
#include <meshfrac/loading/detonation_run.h>
#include <meshfrac/loading/reactive_euler_solver.h>
#include <sstream>

namespace meshfrac
{
  namespace Loading
  {
    namespace
    {
      /// The foremost position where the pressure crosses @p threshold.
      double
      front_position(const ReactiveEulerSolver &solver, const double threshold)
      {
        for (unsigned int i = solver.n_cells() - 1; i > 0; --i)
          {
            const double p_right = solver.state(i).pressure;
            const double p_left  = solver.state(i - 1).pressure;
            if (p_right >= threshold)
              return solver.cell_centre(i);
            if (p_left >= threshold)
              return solver.cell_centre(i - 1) + solver.cell_size() *
                                                   (p_left - threshold) /
                                                   (p_left - p_right);
          }
        return 0;
      }



      /// Least-squares slope of the points (t, x) with x in [x_min, x_max].
      double
      fitted_speed(const std::vector<std::pair<double, double>> &points,
                   const double                                  x_min,
                   const double                                  x_max)
      {
        double       st = 0, sx = 0, stt = 0, stx = 0;
        unsigned int n = 0;
        for (const auto &[t, x] : points)
          if (x >= x_min && x <= x_max)
            {
              st += t;
              sx += x;
              stt += t * t;
              stx += t * x;
              ++n;
            }
        if (n < 2)
          return std::numeric_limits<double>::quiet_NaN();
        return (n * stx - st * sx) / (n * stt - st * st);
      }



      /// The directory of the repository that this file was compiled from.
      std::filesystem::path
      source_directory()
      {
        return std::filesystem::path(__FILE__)
          .parent_path()
          .parent_path()
          .parent_path();
      }



      /// Write front.csv through a temporary file.
      void
      write_front(const std::vector<std::pair<double, double>> &front,
                  const std::string                            &filename)
      {
        const std::string temporary = filename + ".tmp";
        {
          std::ofstream out(temporary);
          out << "time,front_position\n" << std::setprecision(10);
          for (const auto &[t, x] : front)
            out << t << ',' << x << '\n';
          out.close();
          require_input(static_cast<bool>(out), filename + ": cannot write");
        }
        std::filesystem::rename(temporary, filename);
      }
    } // namespace



    namespace
    {
      /// The settings of the run's solver: the burn at U_CJ.
      EulerSettings
      settings_of(const DetonationParameters &parameters, const CJState &cj)
      {
        EulerSettings settings = parameters.euler;
        settings.burn_speed    = cj.detonation_speed;
        return settings;
      }
    } // namespace



    DetonationRows::DetonationRows(const DetonationParameters &parameters_in)
      : parameters(parameters_in)
      , cj_state(TwoGammaGas(parameters.gas).chapman_jouguet())
      , euler(TwoGammaGas(parameters.gas), settings_of(parameters, cj_state))
      , last_row(std::max(1l,
                          std::lround(parameters.end_time /
                                      parameters.output_interval)))
    {
      const TwoGammaGas &gas = euler.gas_model();
      const CJState     &cj  = cj_state;
      const GasState unburnt{cj.initial_density, 0, cj.initial_pressure, 1};
      const GasState driver{cj.pressure /
                              (gas.gas_constant(0) * cj.temperature),
                            0,
                            cj.pressure,
                            0};
      const bool ignite = parameters.euler.reaction == ReactionModel::arrhenius;
      euler.set_initial_state([&](const double x) {
        return ignite && x < parameters.ignition_length ? driver : unburnt;
      });

      const double       L = parameters.euler.length;
      const unsigned int n_intervals =
        std::max(1l,
                 std::lround(std::ceil(L / parameters.station_spacing - 1e-9)));
      for (unsigned int j = 0; j <= n_intervals; ++j)
        station_positions.push_back(
          std::min(j * parameters.station_spacing, L));
    }



    void
    DetonationRows::advance_to_next_row(const std::function<void()> &after_step)
    {
      AssertThrow(current_row < last_row,
                  dealii::ExcMessage("the detonation run has ended"));
      ++current_row;
      const double t_row =
        std::min(current_row * parameters.output_interval, parameters.end_time);
      while (euler.time() < t_row * (1 - 1e-12))
        {
          euler.advance(t_row - euler.time());
          if (after_step)
            after_step();
        }
    }



    std::vector<double>
    DetonationRows::wall_pressures() const
    {
      std::vector<double> row;
      for (const double x : station_positions)
        row.push_back(euler.wall_pressure(x));
      return row;
    }



    void
    DetonationRows::serialize(Archive &archive)
    {
      archive.section("DetonationRows");
      archive &current_row;
      euler.serialize(archive);
    }



    DetonationResult
    simulate_detonation(const DetonationParameters &parameters,
                        std::ostream               &progress)
    {
      DetonationRows             rows(parameters);
      const ReactiveEulerSolver &solver = rows.solver();
      DetonationResult           result;
      result.cj             = rows.cj();
      const CJState &cj     = result.cj;
      const double   L      = parameters.euler.length;
      const double   mass_0 = solver.total_mass(),
                   energy_0 = solver.total_energy();

      result.table.gas      = parameters.gas.named_values();
      result.table.stations = rows.stations();

      const double threshold =
        cj.initial_pressure + 0.5 * (cj.pressure - cj.initial_pressure);
      bool       tracking = true;
      const auto record   = [&]() {
        result.table.add_row(solver.time(), rows.wall_pressures());
        if (tracking)
          {
            const double x_front = front_position(solver, threshold);
            tracking             = x_front < 0.95 * L;
            if (tracking)
              result.front.emplace_back(solver.time(), x_front);
          }
      };

      dealii::Timer timer;
      double        last_progress = 0;
      record();
      while (rows.row() < rows.n_rows())
        {
          rows.advance_to_next_row([&]() {
            const double wall = timer.wall_time();
            if (parameters.progress_interval > 0 &&
                wall - last_progress >= parameters.progress_interval)
              {
                last_progress         = wall;
                const double fraction = solver.time() / parameters.end_time;
                progress << "meshfrac-detonation: step " << solver.n_steps()
                         << ", t = " << std::setprecision(4) << solver.time()
                         << " s (" << std::setprecision(3) << 100 * fraction
                         << "%), wall " << wall << " s, ETA "
                         << wall * (1 - fraction) / fraction << " s"
                         << std::endl;
              }
          });
          record();
        }
      result.wall_time = timer.wall_time();

      result.measured_front_speed =
        fitted_speed(result.front, 0.2 * L, 0.8 * L);
      double       sum = 0;
      unsigned int n   = 0;
      for (unsigned int row = 0; row < result.table.times.size(); ++row)
        {
          const double t = result.table.times[row] * cj.detonation_speed / L;
          if (t >= 0.5 && t <= 1)
            {
              sum += result.table.pressure(row, 0);
              ++n;
            }
        }
      result.plateau_pressure =
        n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
      result.mass_change   = (solver.total_mass() - mass_0) / mass_0;
      result.energy_change = (solver.total_energy() - energy_0) / energy_0;
      result.n_steps       = solver.n_steps();
      result.cell_size     = solver.cell_size();
      return result;
    }



    void
    declare_detonation_parameters(dealii::ParameterHandler &prm)
    {
      DetonationParameters::declare(prm);
    }



    void
    run_detonation(dealii::ParameterHandler &prm, const std::string &)
    {
      DetonationParameters parameters;
      parameters.parse(prm);
      const std::filesystem::path directory(parameters.output_directory);

      run_on_root(MPI_COMM_WORLD, [&]() {
        prepare_output_directory(directory, prm);

        const DetonationResult result =
          simulate_detonation(parameters, std::cout);
        const CJState &cj = result.cj;
        result.table.write((directory / "pressure_history.txt").string());
        write_front(result.front, (directory / "front.csv").string());

        bool plotted = false;
        if (parameters.plot)
          {
            const auto script =
              source_directory() / "scripts" / "plot_detonation.py";
            std::ostringstream command;
            command << '"' << parameters.python << "\" \"" << script.string()
                    << "\" \"" << directory.string() << "\" --cj-speed "
                    << cj.detonation_speed << " --cj-pressure " << cj.pressure
                    << " --stations ";
            for (unsigned int i = 0; i < parameters.plot_stations.size(); ++i)
              command << (i > 0 ? "," : "") << parameters.plot_stations[i];
            plotted = std::filesystem::exists(script) &&
                      std::system(command.str().c_str()) == 0;
            if (!plotted)
              std::cout
                << "meshfrac-detonation: warning: the plots were not made ("
                << command.str() << " failed)" << std::endl;
          }

        const unsigned int n_cells = parameters.euler.n_cells;
        JsonSummary        summary;
        summary.set("cj_velocity", cj.detonation_speed);
        summary.set("cj_pressure", cj.pressure);
        summary.set("cj_temperature", cj.temperature);
        summary.set("cj_density", cj.density);
        summary.set("cj_sound_speed", cj.sound_speed);
        summary.set("taylor_plateau_pressure", cj.plateau_pressure);
        summary.set("taylor_plateau_sound_speed", cj.plateau_sound_speed);
        summary.set("plateau_pressure", result.plateau_pressure);
        summary.set("measured_front_speed", result.measured_front_speed);
        summary.set("front_speed_relative_error",
                    result.measured_front_speed / cj.detonation_speed - 1);
        summary.set("reaction",
                    parameters.euler.reaction == ReactionModel::arrhenius ?
                      "Arrhenius" :
                      "programmed burn");
        summary.set("n_cells", n_cells);
        summary.set("cell_size", result.cell_size);
        summary.set("end_time", parameters.end_time);
        summary.set("steps", result.n_steps);
        summary.set("n_stations",
                    static_cast<unsigned int>(result.table.stations.size()));
        summary.set("n_times",
                    static_cast<unsigned int>(result.table.times.size()));
        summary.set("mass_relative_change", result.mass_change);
        summary.set("energy_relative_change", result.energy_change);
        summary.set("wall_time_s", result.wall_time);
        summary.set("cell_steps_per_second",
                    static_cast<double>(n_cells) * result.n_steps /
                      result.wall_time);
        summary.set_bool("plots", plotted);
        summary.write((directory / "summary.json").string());

        std::cout << "meshfrac-detonation: U_CJ = " << std::setprecision(5)
                  << cj.detonation_speed << " m/s, P_CJ = " << cj.pressure
                  << " Pa, T_CJ = " << cj.temperature << " K; front speed "
                  << result.measured_front_speed << " m/s, plateau "
                  << result.plateau_pressure << " Pa (Taylor-Zeldovich "
                  << cj.plateau_pressure << " Pa); " << result.n_steps
                  << " steps in " << std::setprecision(3) << result.wall_time
                  << " s; output in " << directory.string() << "/" << std::endl;
      });
    }
  } // namespace Loading
} // namespace meshfrac
