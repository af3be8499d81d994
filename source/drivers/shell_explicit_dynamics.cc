#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/shared_tria.h>
#include <iomanip>
#include <meshfrac/drivers/shell_explicit_dynamics.h>
#include <meshfrac/postprocess/strain_gauges.h>
#include <meshfrac/shell/shell_gauge_probes.h>
#include <meshfrac/loading/pressure_history.h>
#include <meshfrac/loading/radial_velocity.h>
#include <meshfrac/shell/mid_surface_locator.h>
#include <meshfrac/shell/shell_explicit_system.h>
#include <meshfrac/shell/tube_shell.h>
#include <meshfrac/shell/solution_series.h>
#include <meshfrac/time_integration/central_difference.h>
#include <meshfrac/time_integration/explicit_loop.h>

namespace meshfrac
{
  namespace Drivers
  {
    using namespace dealii;
    using namespace TimeIntegration;
    using namespace Shell;



    void
    run_shell_explicit_dynamics(const Parameters        &parameters,
                                const std::string       &directory,
                                Postprocess::RunSummary &summary,
                                std::ostream            &out)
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
                                 material,
                                 tube_director,
                                 [pressure, load_factor](const Point<3> &x,
                                                         const double    t) {
                                   return pressure->pressure(x[0], t) *
                                          load_factor;
                                 },
                                 dynamics.mass_scaling_time_step /
                                   dynamics.courant_factor);
      if (parameters.boundary_conditions.fixed_ends())
        {
          // u_x = 0 through the thickness, as the EFG's condition on the end
          // faces: u_x of the mid-surface and the rotation alpha about the
          // hoop direction (which moves the fibre points axially).
          const double length = geometry.tube_length;
          const auto   at_end = [length](const Point<3> &x) {
            return std::abs(x[0]) <= 1e-9 * length ||
                   std::abs(x[0] - length) <= 1e-9 * length;
          };
          system.fix_component(at_end, 0);
          system.fix_component(at_end, 3);
        }
      if (const double v0 = parameters.loading.initial_radial_velocity; v0 != 0)
        system.set_initial_velocity(
          [v0](const Point<3> &x) { return Loading::radial_velocity(v0, x); });
      const double critical_stress =
        parameters.fracture.critical_stress(material.yield_stress);
      const auto n_vertices = triangulation.n_used_vertices();
      const auto n_cells    = triangulation.n_active_cells();
      const auto n_points =
        n_cells * Shell::shell_quadrature(
                    tube_section(geometry, material).n_thickness_points)
                    .size();
      const double in_plane_step = system.in_plane_time_step();
      if (root)
        {
          out << "meshfrac: explicit Mindlin shell (finite rotations, "
              << material.model_names().name(material.model) << "): " << n_cells
              << " elements, " << system.get_dof_handler().n_dofs()
              << " unknowns, stable step " << std::setprecision(3)
              << system.stable_time_step()
              << " s (shortest edge / in-plane wave speed " << in_plane_step
              << " s)";
          if (system.n_mass_scaled_cells() > 0)
            out << ", mass scaling: " << system.n_mass_scaled_cells()
                << " elements, added mass " << system.added_mass_fraction()
                << " of the tube's";
          if (parameters.fracture.enable)
            out << ", erosion at max principal stress " << critical_stress
                << " Pa";
          out << '\n';
        }
      const double volume = system.material_volume();

      Shell::ExplicitGaugeProbe       probe(system);
      const Postprocess::StrainGauges gauges(geometry,
                                             parameters.output.gauge_points,
                                             probe,
                                             comm);
      Shell::SolutionSeries           solution(directory, comm);
      unsigned long long              eroded = 0;
      DistributedVector               ghosted_velocity;
      system.initialize_vector(ghosted_velocity);

      ExplicitLoopHooks hooks;
      hooks.after_step = [&](const CentralDifference::StepInfo &info) {
        // The criterion every Fracture/Evaluation interval steps, as the
        // EFG fracture model evaluates it.
        if (!parameters.fracture.enable ||
            info.step % parameters.fracture.evaluation_interval != 0)
          return;
        const unsigned long long before = eroded;
        eroded += Utilities::MPI::sum<unsigned long long>(
          system.erode_overstressed_cells(critical_stress), comm);
        if (before == 0 && eroded > 0 && root)
          out << "meshfrac: erosion: first " << eroded
              << " elements eroded at t = " << info.time << " s, step "
              << info.step << '\n';
      };
      hooks.solver_columns = [&]() {
        SolverColumns columns;
        columns.broken_bonds = eroded;
        return columns;
      };
      hooks.gauges       = &gauges;
      hooks.write_output = [&](const double             time,
                               const DistributedVector &velocity) {
        ghosted_velocity.copy_locally_owned_data_from(velocity);
        ghosted_velocity.update_ghost_values();
        solution.write(time,
                       system.get_dof_handler(),
                       system.ghosted_displacement(),
                       ghosted_velocity,
                       system.cell_fields());
      };
      const ExplicitLoopResult result =
        run_explicit_loop(system,
                          {end_time, dynamics, {}},
                          directory,
                          hooks,
                          out);

      const double wall  = result.wall_time;
      const auto   steps = result.steps;
      add_explicit_summary(summary, result, double(n_vertices));
      summary.method              = "Mindlin shell";
      summary.n_particles         = n_vertices;
      summary.n_quadrature_points = n_points;
      summary.n_cells             = n_cells;
      summary.n_dofs              = system.get_dof_handler().n_dofs();
      summary.material_volume     = volume;
      summary.broken_bonds        = eroded;
      summary.fragments           = 1;
      summary.solver_keys.set("eroded_elements",
                              static_cast<std::int64_t>(eroded));
      if (dynamics.mass_scaling_time_step > 0)
        {
          summary.solver_keys.set("added_mass_fraction",
                                  system.added_mass_fraction());
          summary.solver_keys.set("mass_scaled_elements",
                                  static_cast<std::int64_t>(
                                    system.n_mass_scaled_cells()));
        }
      if (root)
        out << "meshfrac: " << steps << " steps in " << std::setprecision(4)
            << wall << " s: " << double(n_vertices) * steps / wall
            << " node-steps/s, energy error " << result.energy.relative_error()
            << ", " << eroded << " eroded elements\n";
    }
  } // namespace Drivers
} // namespace meshfrac
