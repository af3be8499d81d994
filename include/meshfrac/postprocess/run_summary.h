#ifndef meshfrac_postprocess_run_summary_h
#define meshfrac_postprocess_run_summary_h

#include <cstdint>
#include <meshfrac/core/json_summary.h>
#include <optional>
#include <string>

namespace meshfrac
{
  namespace Postprocess
  {
    /**
     * The summary.json of a run (doc/architecture.md, "Outputs"): the keys
     * of the user contract as typed members, filled by the driver of the
     * run, and the keys that a solver adds in solver_keys. write() is the
     * one place that names the contract keys; it writes them in a fixed
     * order (a member left empty is left out), then the solver's keys in
     * the order they were set.
     */
    struct RunSummary
    {
      /// "explicit dynamics", "static" or "mesh only".
      std::string analysis;
      /// Set by the Mindlin shell ("Mindlin shell"); EFG runs leave it out.
      std::optional<std::string> method;
      unsigned int               n_mpi_ranks = 1;

      /// The discretisation.
      std::optional<std::int64_t> n_cells, n_particles, n_quadrature_points,
        n_dofs;
      /// The sum of the quadrature weights and the closed-form volume of
      /// the geometry [m^3].
      std::optional<double> material_volume, exact_material_volume;

      /// The time loop (static runs: one step).
      std::int64_t          steps = 0;
      std::optional<double> end_time;

      /// The energies at the end of an explicit run [J] and the relative
      /// error of their balance.
      struct Energies
      {
        double kinetic = 0, internal = 0, plastic = 0, external = 0,
               relative_error = 0;
      };
      std::optional<Energies> energies;

      /// Fracture: intact bonds at the start, broken bonds (eroded
      /// elements for the shell) and fragments at the end.
      std::optional<std::int64_t> n_bonds, broken_bonds, fragments;

      /// Timings [s]: of the time loop (or solve), its particle-steps per
      /// second, its solution output, and of the whole run.
      std::optional<double> wall_time_s, particle_steps_per_second,
        time_output_s, total_wall_time_s;

      /// The keys a solver adds (crack statistics, solver reports, ...).
      JsonSummary solver_keys;

      /// The JSON object: the contract keys, then solver_keys.
      JsonSummary
      to_json() const;

      /// Write to_json() to @p filename (atomically, JsonSummary::write()).
      void
      write(const std::string &filename) const;
    };
  } // namespace Postprocess
} // namespace meshfrac

#endif
