#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/shared_tria.h>
#include <iomanip>
#include <meshfrac/drivers/shell_static.h>
#include <meshfrac/loading/pressure_history.h>
#include <meshfrac/postprocess/csv_writer.h>
#include <meshfrac/postprocess/strain_gauges.h>
#include <meshfrac/shell/shell_gauge_probes.h>
#include <meshfrac/shell/shell_static_solver.h>
#include <meshfrac/shell/tube_shell.h>

namespace meshfrac
{
  namespace Drivers
  {
    using namespace dealii;
    using namespace Shell;

    void
    run_shell_static(const Parameters        &parameters,
                     const std::string       &directory,
                     Postprocess::RunSummary &summary,
                     std::ostream            &out)
    {
      const MPI_Comm comm     = MPI_COMM_WORLD;
      const bool     root     = Utilities::MPI::this_mpi_process(comm) == 0;
      const auto    &geometry = parameters.geometry;
      const auto    &material = parameters.material;
      const double   time     = parameters.solver.end_time;

      parallel::shared::Triangulation<2, 3> triangulation(comm);
      create_tube_mid_surface(geometry,
                              directory + "/mid_surface.msh",
                              triangulation);
      ShellStaticSolver solver(triangulation,
                               tube_section(geometry, material),
                               tube_director);

      const std::shared_ptr<const Loading::PressureHistory> pressure =
        Loading::create_pressure_history(parameters.loading,
                                         geometry.tube_length,
                                         time);
      const double load_factor =
        geometry.inner_radius() /
        (0.5 * (geometry.inner_radius() + geometry.outer_radius()));
      solver.add_surface_load(
        [=](const Point<3> &x, const Tensor<1, 3> &normal) {
          return pressure->pressure(x[0], time) * load_factor * normal;
        });
      add_tube_supports(solver,
                        triangulation,
                        geometry,
                        parameters.boundary_conditions.fixed_ends());

      Timer                   timer(comm, true);
      const ShellStaticReport report = solver.solve();
      timer.stop();
      const double wall = timer.wall_time();
      if (root)
        out << "meshfrac: static Mindlin shell: " << report.n_cells
            << " elements, " << report.n_dofs << " unknowns, " << report.solver
            << ", relative residual " << std::setprecision(3)
            << report.relative_residual << ", " << wall << " s\n";

      Shell::StaticGaugeProbe         probe(solver, comm);
      const Postprocess::StrainGauges gauges(geometry,
                                             parameters.output.gauge_points,
                                             probe,
                                             comm);
      const std::vector<double> strains = gauges.hoop_strains();
      std::vector<std::pair<std::string, double>> named;
      std::vector<std::string>                    columns = {"time"};
      std::vector<double>                         row     = {time};
      for (unsigned int k = 0; k < strains.size(); ++k)
        {
          named.emplace_back(gauges.names()[k], strains[k]);
          columns.push_back(gauges.names()[k]);
          row.push_back(strains[k]);
        }
      Postprocess::CsvWriter(directory + "/gauges.csv", columns, comm)
        .add_row(row);
      solver.write_solution(directory, time, material.initial_temperature);

      summary.analysis            = "static";
      summary.method              = "Mindlin shell";
      summary.n_mpi_ranks         = Utilities::MPI::n_mpi_processes(comm);
      summary.n_particles         = triangulation.n_used_vertices();
      summary.n_quadrature_points = report.n_quadrature_points;
      summary.n_cells             = report.n_cells;
      summary.n_dofs              = report.n_dofs;
      summary.material_volume     = report.material_volume;
      summary.steps               = 1;
      summary.broken_bonds        = 0;
      summary.fragments           = 0;
      summary.wall_time_s         = wall;
      summary.particle_steps_per_second =
        wall > 0 ? triangulation.n_used_vertices() / wall : 0.;
      auto &keys = summary.solver_keys;
      keys.set("solver", report.solver);
      keys.set("relative_residual", report.relative_residual);
      keys.set("strain_energy", report.strain_energy);
      keys.set("gauge_hoop_strains", named);
    }
  } // namespace Drivers
} // namespace meshfrac
