#ifndef meshfrac_core_simulation_h
#define meshfrac_core_simulation_h

#include <deal.II/base/parameter_handler.h>
#include <meshfrac/application/parameters.h>
#include <meshfrac/application/program.h>
#include <meshfrac/geometry/background_mesh.h>
#include <meshfrac/postprocess/run_summary.h>

namespace meshfrac
{
  /**
   * One meshfrac run, following the data flow of doc/architecture: the
   * parameters build the notched tube with gmsh, deal.II reads it as the
   * background mesh, the explicit EFG solver advances it to the End time (or
   * the static EFG solver finds the equilibrium under the load at the End
   * time; End time = 0 stops after the mesh), and
   * the output directory receives the mesh, the summary and the parameters as
   * used. Collective over MPI_COMM_WORLD.
   */
  class Simulation
  {
  public:
    /// How a run starts.
    enum class Start
    {
      /// From t = 0, in a directory prepared for it.
      fresh,
      /// From the newest checkpoint of its output directory, whose
      /// parameters.prm the parameters were read from and which stays as
      /// it is.
      resume,
      /// The same with another Solver/End time (`--end-time`): once the
      /// checkpoint is found to be of the directory's parameters.prm, that
      /// file is rewritten with the new end time and summary.json removed.
      resume_with_new_end_time
    };

    /**
     * @p prm holds the parsed parameter file (it is written back to
     * parameters.prm); @p parameters the validated values; @p start says
     * whether the run goes on from a checkpoint.
     */
    Simulation(const dealii::ParameterHandler &prm,
               const Parameters               &parameters,
               Start                           start = Start::fresh);

    /// Run; throws InputError for an option that is not available.
    void
    run();

    /// Declare all entries of meshfrac's parameter file.
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /// Entry point for run_program(): parse @p prm and run.
    static void
    run_from_parameters(dealii::ParameterHandler &prm,
                        const std::string        &filename);

    /**
     * Entry point for `meshfrac --resume OUTPUT_DIR [--end-time T]`: @p prm
     * holds the directory's parameters.prm; go on from its newest
     * checkpoint, to the end time of @p request if it gives one (which must
     * be a positive number of seconds later than the checkpoint; an
     * InputError otherwise).
     */
    static void
    resume_from_parameters(dealii::ParameterHandler &prm,
                           const ResumeRequest      &request);

  private:
    /// Throw InputError for every chosen option that is not implemented yet.
    void
    check_availability() const;

    /// Solver/Method = Mindlin shell: the static or explicit shell driver.
    void
    run_shell(Postprocess::RunSummary &summary) const;

    /// Solver/Method = EFG: the background mesh, then (End time > 0) the
    /// static or explicit EFG driver.
    void
    run_efg(Postprocess::RunSummary &summary) const;

    /// The summary of a run that stops after the mesh (End time = 0).
    static void
    summary_of_mesh(const Geometry::MeshMeasures &measures,
                    Postprocess::RunSummary      &summary);

    const dealii::ParameterHandler &prm;
    const Parameters               &parameters;
    const Start                     start;
  };
} // namespace meshfrac

#endif
