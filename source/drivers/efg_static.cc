#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <iomanip>
#include <meshfrac/drivers/efg_static.h>
#include <meshfrac/efg_solid/efg_gauge_probes.h>
#include <meshfrac/efg_solid/efg_static_solver.h>
#include <meshfrac/geometry/boundary_ids.h>
#include <meshfrac/loading/pressure_history.h>
#include <meshfrac/material/material_point_state.h>
#include <meshfrac/postprocess/csv_writer.h>
#include <meshfrac/postprocess/patch_series.h>
#include <meshfrac/postprocess/strain_gauges.h>

namespace meshfrac
{
  namespace Drivers
  {
    using namespace dealii;
    using EFGSolid::EFGStaticReport;
    using EFGSolid::EFGStaticSolver;

    namespace
    {
      /**
       * Write the particle cloud of @p solver's solution at @p time to
       * solution.pvd in @p directory: displacement, the stresses of
       * Grad u_h at the particles and the trivial fields of a static elastic
       * state at @p temperature (see run_efg_static()). Collective.
       */
      void
      write_static_solution(const EFGStaticSolver &solver,
                            const double           time,
                            const double           temperature,
                            const std::string     &directory)
      {
        const auto             &particles = solver.particles();
        std::vector<Point<3>> positions;
        std::vector<Postprocess::PatchSeries<0>::Item> items;
        for (unsigned int i = 0; i < particles.n_locally_owned(); ++i)
          {
            positions.push_back(particles.position(i));
            items.push_back({{particles.position(i)}});
          }
        std::vector<Tensor<1, 3>> u;
        std::vector<Tensor<2, 3>> grad_u;
        solver.evaluate_local(positions, u, grad_u);
        const unsigned int  n = positions.size();
        std::vector<double> von_mises(n), max_principal(n);
        for (unsigned int i = 0; i < n; ++i)
          {
            const SymmetricTensor<2, 3> sigma = solver.stress(grad_u[i]);
            von_mises[i]     = Material::von_mises_stress(sigma);
            max_principal[i] = eigenvalues(sigma)[0];
          }
        Postprocess::PatchSeries<0> writer(directory,
                                           "solution",
                                           particles.get_communicator());
        writer.write(time,
                     items,
                     {{"displacement", u},
                      {"velocity", std::vector<Tensor<1, 3>>(n)}},
                     {{"effective_stress", von_mises},
                      {"max_principal_stress", max_principal},
                      {"equivalent_plastic_strain", std::vector<double>(n)},
                      {"temperature", std::vector<double>(n, temperature)},
                      {"damage", std::vector<double>(n)}});
      }
    } // namespace



    void
    run_efg_static(const Parameters                              &parameters,
                   const parallel::distributed::Triangulation<3> &triangulation,
                   const std::string                             &directory,
                   Postprocess::RunSummary                       &summary,
                   std::ostream                                  &out)
    {
      const MPI_Comm comm     = triangulation.get_communicator();
      const bool     root     = Utilities::MPI::this_mpi_process(comm) == 0;
      const auto    &geometry = parameters.geometry;
      const auto    &material = parameters.material;
      const double   time     = parameters.solver.end_time;

      EFGStaticSolver solver(triangulation,
                             parameters.efg,
                             material.youngs_modulus,
                             material.poissons_ratio);
      EFG::add_notch_slot(geometry, solver.visibility());

      const std::shared_ptr<const Loading::PressureHistory> pressure =
        Loading::create_pressure_history(parameters.loading,
                                         geometry.tube_length,
                                         time);
      solver.add_traction(Geometry::BoundaryIds::inner_surface,
                          [pressure, time](const Point<3>     &x,
                                           const Tensor<1, 3> &normal) {
                            return -pressure->pressure(x[0], time) * normal;
                          });
      if (parameters.boundary_conditions.fixed_ends())
        for (const auto end : {Geometry::BoundaryIds::ignition_end,
                               Geometry::BoundaryIds::far_end})
          solver.add_dirichlet(end,
                               {{true, false, false}},
                               [](const Point<3> &) {
                                 return Tensor<1, 3>();
                               });

      Timer                 timer(comm, true);
      const EFGStaticReport report = solver.solve();
      timer.stop();
      const double wall = timer.wall_time();
      if (root)
        out << "meshfrac: static EFG: " << report.n_particles << " particles, "
            << report.n_quadrature_points << " quadrature points, "
            << report.solver << ": " << report.iterations
            << " iterations, relative residual " << std::setprecision(3)
            << report.relative_residual << ", " << report.n_free_rigid_modes
            << " free rigid modes removed, " << wall << " s\n";

      EFGSolid::StaticGaugeProbe      probe(solver, comm);
      const Postprocess::StrainGauges gauges(geometry,
                                             parameters.output.gauge_points,
                                             probe,
                                             comm);
      std::vector<std::string> columns = {"time"};
      columns.insert(columns.end(),
                     gauges.names().begin(),
                     gauges.names().end());
      std::vector<double> row = {time};
      for (const double strain : gauges.hoop_strains())
        row.push_back(strain);
      Postprocess::CsvWriter(directory + "/gauges.csv", columns, comm)
        .add_row(row);
      write_static_solution(solver,
                            time,
                            material.initial_temperature,
                            directory);

      summary.analysis            = "static";
      summary.n_mpi_ranks         = Utilities::MPI::n_mpi_processes(comm);
      summary.n_particles         = report.n_particles;
      summary.n_quadrature_points = report.n_quadrature_points;
      summary.n_cells             = triangulation.n_global_active_cells();
      summary.material_volume     = report.material_volume;
      summary.steps               = 1;
      summary.broken_bonds        = 0;
      summary.fragments           = 0;
      summary.wall_time_s         = wall;
      summary.particle_steps_per_second =
        wall > 0 ? double(report.n_particles) / wall : 0.;
      auto &keys = summary.solver_keys;
      keys.set("solver", report.solver);
      keys.set("solver_iterations", report.iterations);
      keys.set("relative_residual", report.relative_residual);
      keys.set("n_free_rigid_modes", report.n_free_rigid_modes);
      keys.set("load_imbalance", report.load_imbalance);
      keys.set("n_unseen_particles", report.n_unseen_particles);
    }
  } // namespace Drivers
} // namespace meshfrac
