#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/shared_tria.h>
#include <iomanip>
#include <meshfrac/loading/pressure_history.h>
#include <meshfrac/postprocess/csv_writer.h>
#include <meshfrac/postprocess/progress_reporter.h>
#include <meshfrac/shell/mid_surface_locator.h>
#include <meshfrac/shell/solution_series.h>
#include <meshfrac/solvers/central_difference.h>
#include <meshfrac/solvers/efg_explicit_solver.h>
#include <meshfrac/solvers/shell_explicit_solver.h>
#include <meshfrac/solvers/shell_explicit_system.h>
#include <meshfrac/solvers/shell_static.h>

namespace meshfrac
{
  namespace Solvers
  {
    using namespace dealii;

    namespace
    {
      /// The strain gauges on the shell's mid-surface.
      class ShellGauges
      {
      public:
        ShellGauges(const Parameters          &parameters,
                    const ShellExplicitSystem &system)
          : system(system)
        {
          for (const auto &gauge : parameters.output.gauge_points)
            {
              const auto [point, hoop] =
                gauge_location(parameters.geometry, gauge);
              const auto [cell, rs] =
                Shell::locate_on_mid_surface(system.model(), point);
              locations.push_back({cell, rs, hoop});
            }
        }

        /// The hoop strains of all gauges (same on all ranks). Collective.
        std::vector<double>
        hoop_strains() const
        {
          std::vector<double> strains(locations.size(), 0.);
          for (unsigned int k = 0; k < locations.size(); ++k)
            if (const auto &[cell, rs, hoop] = locations[k];
                cell->is_locally_owned())
              {
                const Tensor<2, 3> F =
                  unit_symmetric_tensor<3>() +
                  Shell::displacement_gradient(
                    system.model().element(cell),
                    system.element_values(cell, system.ghosted_displacement()),
                    rs[0],
                    rs[1],
                    0);
                strains[k] = std::log((F * hoop).norm());
              }
          Utilities::MPI::sum(
            strains,
            system.ghosted_displacement().get_mpi_communicator(),
            strains);
          return strains;
        }

      private:
        struct Location
        {
          ShellExplicitSystem::CellIterator cell;
          Point<2>                          rs;
          Tensor<1, 3>                      hoop;
        };
        const ShellExplicitSystem &system;
        std::vector<Location>      locations;
      };
    } // namespace



    void
    run_shell_explicit_dynamics(const Parameters  &parameters,
                                const std::string &directory,
                                JsonSummary       &summary,
                                std::ostream      &out)
    {
      const MPI_Comm comm     = MPI_COMM_WORLD;
      const bool     root     = Utilities::MPI::this_mpi_process(comm) == 0;
      const auto    &geometry = parameters.geometry;
      const auto    &material = parameters.material;
      const double   end_time = parameters.solver.end_time;
      const auto    &dynamics = parameters.explicit_dynamics;
      parallel::shared::Triangulation<2, 3> triangulation(comm);
      create_tube_mid_surface(geometry,
                              directory + "/mid_surface.msh",
                              triangulation);
      const std::shared_ptr<const Loading::PressureHistory> pressure =
        Loading::create_pressure_history(parameters.loading,
                                         geometry.tube_length,
                                         end_time);
      // The resultant of p on the inner surface per unit mid-surface area.
      const double load_factor =
        geometry.inner_radius() /
        (0.5 * (geometry.inner_radius() + geometry.outer_radius()));
      ShellExplicitSystem system(triangulation,
                                 tube_section(geometry, material),
                                 material.density,
                                 tube_director,
                                 [pressure, load_factor](const Point<3> &x,
                                                         const double    t) {
                                   return pressure->pressure(x[0], t) *
                                          load_factor;
                                 });
      if (parameters.boundary_conditions.axial_constraint == "fixed ends")
        {
          const double length = geometry.tube_length;
          system.fix_displacement_component(
            [length](const Point<3> &x) {
              return std::abs(x[0]) <= 1e-9 * length ||
                     std::abs(x[0] - length) <= 1e-9 * length;
            },
            0);
        }
      const double critical_stress =
        parameters.fracture.critical_stress_factor * material.yield_stress;
      const auto n_vertices = triangulation.n_used_vertices();
      const auto n_cells    = triangulation.n_active_cells();
      const auto n_points =
        n_cells * Shell::shell_quadrature(
                    tube_section(geometry, material).n_thickness_points)
                    .size();
      const double in_plane_step = system.in_plane_time_step();
      if (root)
        {
          out << "meshfrac: explicit Mindlin shell (linear kinematics): "
              << n_cells << " elements, " << system.get_dof_handler().n_dofs()
              << " unknowns, stable step " << std::setprecision(3)
              << system.stable_time_step()
              << " s (shortest edge / in-plane wave speed " << in_plane_step
              << " s)";
          if (parameters.fracture.enable)
            out << ", erosion at max principal stress " << critical_stress
                << " Pa";
          out << '\n';
        }
      const double volume = system.material_volume();

      ShellGauges              gauges(parameters, system);
      Shell::SolutionSeries    solution(directory, comm);
      Postprocess::CsvWriter   statistics(directory + "/statistics.csv",
                                        {"time",
                                           "step",
                                           "dt",
                                           "kinetic_energy",
                                           "internal_energy",
                                           "plastic_work",
                                           "external_work",
                                           "broken_bonds",
                                           "fragments",
                                           "energy_error",
                                           "crack_facets",
                                           "crack_area",
                                           "crack_upstream",
                                           "crack_downstream",
                                           "crack_angle"},
                                        comm);
      std::vector<std::string> gauge_columns = {"time"};
      for (const auto &gauge : parameters.output.gauge_points)
        gauge_columns.push_back(gauge.name);
      Postprocess::CsvWriter        gauge_file(directory + "/gauges.csv",
                                        gauge_columns,
                                        comm);
      Postprocess::ProgressReporter progress(out,
                                             root,
                                             end_time,
                                             dynamics.progress_interval);

      CentralDifference::Settings settings;
      settings.end_time           = end_time;
      settings.courant_factor     = dynamics.courant_factor;
      settings.energy_error_limit = dynamics.energy_error_limit;
      CentralDifference integrator(system, settings);

      double                   next_statistics = 0, next_output = 0;
      double                   last_output_time = -1, last_row_time = -1;
      const DistributedVector *velocity  = nullptr;
      const EnergyBalance     *energy    = nullptr;
      unsigned int             last_step = 0;
      double                   last_time = 0, last_dt = 0;
      unsigned long long       eroded = 0;
      DistributedVector        ghosted_velocity;
      system.initialize_vector(ghosted_velocity);

      const auto write_row =
        [&](const double time, const unsigned int step, const double dt) {
          statistics.add_row({time,
                              double(step),
                              dt,
                              energy->kinetic,
                              energy->internal,
                              energy->plastic,
                              energy->external,
                              double(eroded),
                              1.,
                              energy->relative_error(),
                              0.,
                              0.,
                              0.,
                              0.,
                              0.});
          std::vector<double> row = {time};
          for (const double e : gauges.hoop_strains())
            row.push_back(e);
          gauge_file.add_row(row);
          last_row_time = time;
        };
      const auto write_output = [&](const double time) {
        ghosted_velocity.copy_locally_owned_data_from(*velocity);
        ghosted_velocity.update_ghost_values();
        Vector<double> damage(n_cells);
        for (const auto &cell : triangulation.active_cell_iterators())
          if (cell->is_locally_owned())
            damage[cell->active_cell_index()] = 1;
        system.for_each_intact_cell(system.ghosted_displacement(),
                                    [&](const auto &cell,
                                        const auto &,
                                        const auto &) {
                                      damage[cell->active_cell_index()] = 0;
                                    });
        solution.write(time,
                       system.get_dof_handler(),
                       system.ghosted_displacement(),
                       ghosted_velocity,
                       Shell::elastic_cell_fields(
                         system.model(),
                         system.elasticity(),
                         [&](const auto &cell) {
                           return system.element_values(
                             cell, system.ghosted_displacement());
                         },
                         material.initial_temperature,
                         damage));
        last_output_time = time;
      };

      Timer loop_timer(comm, true);
      try
        {
          integrator.run([&](const CentralDifference::StepInfo &info) {
            velocity  = &info.velocity;
            energy    = &info.energy;
            last_step = info.step;
            last_time = info.time;
            last_dt   = info.time_step;
            if (parameters.fracture.enable)
              {
                const unsigned long long before = eroded;
                eroded += Utilities::MPI::sum<unsigned long long>(
                  system.erode_overstressed_cells(critical_stress), comm);
                if (before == 0 && eroded > 0 && root)
                  out << "meshfrac: erosion: first " << eroded
                      << " elements eroded at t = " << info.time << " s, step "
                      << info.step << '\n';
              }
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
          });
        }
      catch (const std::exception &)
        {
          // The instability guard: a final row and output of the state at
          // which the run stopped, then the diagnostic.
          if (energy != nullptr)
            {
              if (last_row_time != last_time)
                write_row(last_time, last_step, last_dt);
              if (last_output_time != last_time)
                write_output(last_time);
            }
          throw;
        }
      loop_timer.stop();

      const double wall  = loop_timer.wall_time();
      const auto   steps = integrator.n_steps();
      summary.set("analysis", "explicit dynamics");
      summary.set("method", "Mindlin shell");
      summary.set("n_mpi_ranks", Utilities::MPI::n_mpi_processes(comm));
      summary.set("n_particles", static_cast<std::int64_t>(n_vertices));
      summary.set("n_quadrature_points", static_cast<std::int64_t>(n_points));
      summary.set("n_cells", static_cast<std::int64_t>(n_cells));
      summary.set("n_dofs",
                  static_cast<std::int64_t>(system.get_dof_handler().n_dofs()));
      summary.set("material_volume", volume);
      summary.set("steps", static_cast<std::int64_t>(steps));
      summary.set("end_time", last_time);
      summary.set("kinetic_energy", energy->kinetic);
      summary.set("internal_energy", energy->internal);
      summary.set("plastic_work", energy->plastic);
      summary.set("external_work", energy->external);
      summary.set("energy_error", energy->relative_error());
      summary.set("broken_bonds", static_cast<std::int64_t>(eroded));
      summary.set("eroded_elements", static_cast<std::int64_t>(eroded));
      summary.set("fragments", static_cast<std::int64_t>(1));
      summary.set("wall_time_s", wall);
      summary.set("particle_steps_per_second",
                  wall > 0 ? double(n_vertices) * steps / wall : 0.);
      if (root)
        out << "meshfrac: " << steps << " steps in " << std::setprecision(4)
            << wall << " s: " << double(n_vertices) * steps / wall
            << " node-steps/s, energy error " << energy->relative_error()
            << ", " << eroded << " eroded elements\n";
    }
  } // namespace Solvers
} // namespace meshfrac
