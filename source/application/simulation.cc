#include <cmath>
#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <meshfrac/application/simulation.h>
#include <meshfrac/core/input_error.h>
#include <meshfrac/core/memory_usage.h>
#include <meshfrac/core/mpi_tools.h>
#include <meshfrac/core/output_directory.h>
#include <meshfrac/core/parameter_file.h>
#include <meshfrac/drivers/efg_explicit_dynamics.h>
#include <meshfrac/drivers/efg_static.h>
#include <meshfrac/drivers/shell_explicit_dynamics.h>
#include <meshfrac/drivers/shell_static.h>
#include <meshfrac/geometry/background_mesh.h>
#include <meshfrac/geometry/boundary_ids.h>
#include <meshfrac/geometry/notched_tube_mesher.h>
#include <meshfrac/geometry/tube_closed_form.h>
#include <meshfrac/postprocess/mesh_output.h>
#include <meshfrac/time_integration/checkpoint.h>

namespace meshfrac
{
  Simulation::Simulation(const dealii::ParameterHandler &prm,
                         const Parameters               &parameters,
                         const Start                     start)
    : prm(prm)
    , parameters(parameters)
    , start(start)
  {
  }



  void
  Simulation::declare_parameters(dealii::ParameterHandler &prm)
  {
    Parameters::declare(prm);
  }



  void
  Simulation::run_from_parameters(dealii::ParameterHandler &prm,
                                  const std::string &)
  {
    Parameters parameters;
    parameters.parse(prm);
    Simulation(prm, parameters).run();
  }



  void
  Simulation::resume_from_parameters(dealii::ParameterHandler &prm,
                                     const ResumeRequest      &request)
  {
    const std::string &text = request.end_time;
    if (!text.empty())
      {
        std::size_t used  = 0;
        double      value = 0;
        try
          {
            value = std::stod(text, &used);
          }
        catch (const std::exception &)
          {
            used = 0;
          }
        require_input(used == text.size() && std::isfinite(value) && value > 0,
                      "--end-time " + text +
                        ": expected a time in seconds greater than 0");
        prm.enter_subsection("Solver");
        prm.set("End time", text);
        prm.leave_subsection();
      }
    Parameters parameters;
    parameters.parse(prm);
    // The run's own directory, wherever it was named from.
    parameters.output_directory = request.directory;
    Simulation(prm,
               parameters,
               text.empty() ? Start::resume : Start::resume_with_new_end_time)
      .run();
  }



  void
  Simulation::check_availability() const
  {
    using Method         = SolverParameters::Method;
    using Analysis       = SolverParameters::Analysis;
    const auto &solver   = parameters.solver;
    const auto &fracture = parameters.fracture;
    require_input(
      solver.method != Method::mindlin_shell || !fracture.enable ||
        fracture.criterion ==
          Fracture::FractureParameters::Criterion::max_principal_stress,
      "Solver/Method = Mindlin shell erodes elements by "
      "Fracture/Criterion = max principal stress only");
    require_input(solver.method != Method::mindlin_shell || !fracture.enable ||
                    (fracture.fracture_energy == 0 &&
                     fracture.flaw_spacing == 0),
                  "Solver/Method = Mindlin shell erodes elements at once: "
                  "Fracture/Fracture energy and Fracture/Flaw spacing are "
                  "for the EFG bonds (set them to 0)");
    const auto &material = parameters.material;
    require_input(solver.analysis != Analysis::static_linear ||
                    material.model ==
                      Material::MaterialParameters::Model::elastic,
                  "Solver/Analysis = static is linear elastic: Material/Model "
                  "= " +
                    material.model_names().name(material.model) +
                    " is not available with it (set Material/Model = "
                    "elastic)");
    require_input(parameters.explicit_dynamics.mass_scaling_time_step == 0 ||
                    (solver.method == Method::mindlin_shell &&
                     solver.analysis == Analysis::explicit_dynamics),
                  "Explicit dynamics/Mass scaling time step is for explicit "
                  "Mindlin shell runs (Solver/Method = Mindlin shell); set it "
                  "to 0");
    const auto &output = parameters.output;
    require_input((output.checkpoint_interval == 0 &&
                   output.checkpoint_wall_time == 0) ||
                    (solver.method == Method::efg &&
                     solver.analysis == Analysis::explicit_dynamics),
                  "Output/Checkpoint interval and Checkpoint wall time are "
                  "for explicit EFG runs (Solver/Method = EFG, Analysis = "
                  "explicit dynamics); set them to 0");
    require_input(
      parameters.loading.venting == Loading::LoadingParameters::Venting::none ||
        (solver.method == Method::efg &&
         solver.analysis == Analysis::explicit_dynamics && fracture.enable &&
         fracture.propagation ==
           Fracture::FractureParameters::Propagation::crack_tip_opening_angle),
      "Loading/Venting = through cracks vents through the crack tips' "
      "cracks: it needs Solver/Method = EFG, Analysis = explicit dynamics "
      "and Fracture/Propagation = crack tip opening angle");
  }



  void
  Simulation::run()
  {
    using namespace dealii;
    const MPI_Comm comm = MPI_COMM_WORLD;
    Timer          timer(comm, true);

    check_availability();

    const std::filesystem::path directory(parameters.output_directory);
    // Known on rank 0 only: whether this run created the directory.
    bool created = false;
    if (start == Start::fresh)
      run_on_root(comm, [&]() {
        created = !std::filesystem::exists(directory);
        prepare_output_directory(directory, prm);
      });
    else
      require_input(parameters.solver.method == SolverParameters::Method::efg &&
                      parameters.solver.analysis ==
                        SolverParameters::Analysis::explicit_dynamics &&
                      !parameters.solver.mesh_only(),
                    "--resume " + directory.string() +
                      ": only explicit EFG runs have checkpoints");
    Postprocess::RunSummary summary;
    try
      {
        if (parameters.solver.method ==
              SolverParameters::Method::mindlin_shell &&
            !parameters.solver.mesh_only())
          run_shell(summary);
        else
          run_efg(summary);
      }
    catch (const InputError &)
      {
        // Bad input found during the set-up (a table's contents, a mesh
        // entry): a directory this run created holds nothing of use.
        if (created)
          std::filesystem::remove_all(directory);
        throw;
      }
    summary.total_wall_time_s            = timer.wall_time();
    const double                    peak = peak_resident_memory();
    Postprocess::RunSummary::Memory memory =
      summary.memory.value_or(Postprocess::RunSummary::Memory());
    memory.peak_max = Utilities::MPI::max(peak, comm);
    memory.peak_sum = Utilities::MPI::sum(peak, comm);
    summary.memory  = memory;
    if (!summary.wall_time_s)
      summary.wall_time_s = summary.total_wall_time_s;
    run_on_root(comm, [&]() {
      summary.write((directory / "summary.json").string());
    });
  }



  void
  Simulation::run_shell(Postprocess::RunSummary &summary) const
  {
    if (parameters.solver.analysis == SolverParameters::Analysis::static_linear)
      Drivers::run_shell_static(parameters,
                                parameters.output_directory,
                                summary,
                                std::cout);
    else
      Drivers::run_shell_explicit_dynamics(parameters,
                                           parameters.output_directory,
                                           summary,
                                           std::cout);
  }



  void
  Simulation::run_efg(Postprocess::RunSummary &summary) const
  {
    using namespace dealii;
    const MPI_Comm     comm = MPI_COMM_WORLD;
    ConditionalOStream pout(std::cout,
                            Utilities::MPI::this_mpi_process(comm) == 0);
    const std::string &directory = parameters.output_directory;
    const std::string  msh_file  = directory + "/tube.msh";
    run_on_root(comm, [&]() {
      Geometry::write_notched_tube_mesh(parameters.geometry, msh_file);
    });

    parallel::distributed::Triangulation<3> triangulation(comm);
    Geometry::read_background_mesh(msh_file, triangulation);
    // The checkpoint to go on from, checked against this run.
    const TimeIntegration::Checkpoints checkpoints(directory, comm);
    const std::string                  checkpoint =
      start == Start::fresh ? "" : checkpoints.newest();
    if (start == Start::resume_with_new_end_time)
      {
        const double from = checkpoints.time_of(checkpoint);
        require_input(parameters.solver.end_time > from,
                      "--end-time " +
                        format_number(parameters.solver.end_time) +
                        ": not later than the time of " + checkpoint + " (" +
                        format_number(from) + " s)");
        run_on_root(comm, [&]() { record_parameters(directory, prm); });
      }
    if (start != Start::fresh)
      triangulation.load(checkpoint + "/triangulation");
    else
      Geometry::refine_near_notch(parameters.geometry, triangulation);
    const Geometry::MeshMeasures measures =
      Geometry::measure_mesh(triangulation);
    Postprocess::write_background_mesh(triangulation, directory);

    const double exact_volume =
      Geometry::exact_material_volume(parameters.geometry);
    pout << "meshfrac: background mesh: " << measures.n_cells << " hexahedra, "
         << "material volume " << std::setprecision(8)
         << measures.material_volume << " m^3 (exact " << exact_volume
         << ", relative difference " << std::setprecision(3)
         << (measures.material_volume - exact_volume) / exact_volume << ")\n";
    summary.exact_material_volume = exact_volume;

    if (parameters.solver.mesh_only())
      {
        pout << "meshfrac: End time = 0: mesh written to " << directory
             << "/\n";
        summary_of_mesh(measures, summary);
      }
    else if (parameters.solver.analysis ==
             SolverParameters::Analysis::static_linear)
      Drivers::run_efg_static(
        parameters, triangulation, directory, summary, std::cout);
    else
      Drivers::run_efg_explicit_dynamics(
        parameters, triangulation, directory, summary, std::cout, checkpoint);
  }



  void
  Simulation::summary_of_mesh(const Geometry::MeshMeasures &measures,
                              Postprocess::RunSummary      &summary)
  {
    std::vector<std::pair<std::string, double>> areas;
    for (const auto &[id, area] : measures.boundary_areas)
      areas.emplace_back(Geometry::BoundaryIds::name(id), area);
    summary.analysis = "mesh only";
    summary.n_mpi_ranks =
      dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
    summary.n_cells         = measures.n_cells;
    summary.material_volume = measures.material_volume;
    summary.steps           = 0;
    summary.solver_keys.set("boundary_areas", areas);
    summary.solver_keys.set("min_cell_diameter", measures.min_cell_diameter);
    summary.solver_keys.set("max_cell_diameter", measures.max_cell_diameter);
  }
} // namespace meshfrac
