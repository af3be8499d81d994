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
      /// Number of MPI ranks.
      unsigned int               n_mpi_ranks = 1;

      /** @var n_particles
       * The discretisation: number of particles (of vertices for the shell).
       */
      /** @var n_quadrature_points
       * The discretisation: number of quadrature points. */
      /** @var n_dofs
       * The discretisation: number of degrees of freedom (the shell). */
      /// The discretisation: number of cells.
      std::optional<std::int64_t> n_cells, n_particles, n_quadrature_points,
        n_dofs;
      /** @var exact_material_volume
       * The closed-form volume of the geometry [m^3]. */
      /// The sum of the quadrature weights [m^3].
      std::optional<double> material_volume, exact_material_volume;

      /// Number of time steps (static runs: one step).
      std::int64_t          steps = 0;
      /// The simulated time at the end of the time loop [s].
      std::optional<double> end_time;

      /// The energies at the end of an explicit run [J] and the relative
      /// error of their balance.
      struct Energies
      {
        /** @var internal
         * Work of the internal forces [J]. */
        /** @var plastic
         * Plastic work [J]. */
        /** @var external
         * External work, including the initial kinetic energy [J]. */
        /** @var relative_error
         * The relative error of the balance,
         * EnergyBalance::relative_error(). */
        /// Kinetic energy [J].
        double kinetic = 0, internal = 0, plastic = 0, external = 0,
               relative_error = 0;
        /// The stored and separation energies of the independent account
        /// [J] and its relative error (EnergyBalance::StateEnergy,
        /// relative_account_error()).
        double stored = 0, separation = 0, relative_account_error = 0;
      };
      /// The energies (explicit runs).
      std::optional<Energies> energies;

      /** @var broken_bonds
       * Fracture: broken bonds (eroded elements for the shell) at the end.
       */
      /** @var fragments
       * Fracture: number of fragments at the end. */
      /// Fracture: intact bonds at the start.
      std::optional<std::int64_t> n_bonds, broken_bonds, fragments;

      /** @var particle_steps_per_second
       * Particles times steps over the wall time of the time loop (or
       * solve). */
      /** @var time_output_s
       * Wall time of the solution output in the time loop [s]. */
      /** @var total_wall_time_s
       * Wall time of the whole run [s]. */
      /// Wall time of the time loop (or solve) [s].
      std::optional<double> wall_time_s, particle_steps_per_second,
        time_output_s, total_wall_time_s;

      /// The memory of a run (resident set sizes, bytes).
      struct Memory
      {
        /** @var peak_sum
         * The sum over the ranks of their peak resident memory. */
        /// The largest peak resident memory of a rank (VmHWM).
        double peak_max = 0, peak_sum = 0;
        /// Explicit runs: the largest resident memory of a rank when the
        /// time loop starts (after the set-up) and when it ends.
        std::optional<double> loop_start_max, loop_end_max;
      };
      /// The memory: peak_memory_bytes (max over ranks),
      /// peak_memory_bytes_sum, bytes_per_particle (the sum over
      /// n_particles) and, for explicit runs, memory_growth (the loop's
      /// end over its start, minus one).
      std::optional<Memory> memory;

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
