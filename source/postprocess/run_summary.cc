#include <meshfrac/postprocess/run_summary.h>

namespace meshfrac
{
  namespace Postprocess
  {
    JsonSummary
    RunSummary::to_json() const
    {
      JsonSummary json;
      const auto  set = [&json](const char *key, const auto &value) {
        if (value)
          json.set(key, *value);
      };
      json.set("analysis", analysis);
      set("method", method);
      json.set("n_mpi_ranks", n_mpi_ranks);
      set("n_cells", n_cells);
      set("n_particles", n_particles);
      set("n_quadrature_points", n_quadrature_points);
      set("n_dofs", n_dofs);
      set("material_volume", material_volume);
      set("exact_material_volume", exact_material_volume);
      json.set("steps", steps);
      set("end_time", end_time);
      if (energies)
        {
          json.set("kinetic_energy", energies->kinetic);
          json.set("internal_energy", energies->internal);
          json.set("plastic_work", energies->plastic);
          json.set("external_work", energies->external);
          json.set("energy_error", energies->relative_error);
          json.set("stored_energy", energies->stored);
          json.set("separation_energy", energies->separation);
          json.set("energy_account_error", energies->relative_account_error);
        }
      set("n_bonds", n_bonds);
      set("broken_bonds", broken_bonds);
      set("fragments", fragments);
      set("wall_time_s", wall_time_s);
      set("particle_steps_per_second", particle_steps_per_second);
      set("time_output_s", time_output_s);
      set("total_wall_time_s", total_wall_time_s);
      if (memory)
        {
          json.set("peak_memory_bytes", memory->peak_max);
          json.set("peak_memory_bytes_sum", memory->peak_sum);
          if (n_particles && *n_particles > 0)
            json.set("bytes_per_particle", memory->peak_sum / *n_particles);
          if (memory->loop_start_max && memory->loop_end_max &&
              *memory->loop_start_max > 0)
            json.set("memory_growth",
                     *memory->loop_end_max / *memory->loop_start_max - 1);
        }
      json.append(solver_keys);
      return json;
    }



    void
    RunSummary::write(const std::string &filename) const
    {
      to_json().write(filename);
    }
  } // namespace Postprocess
} // namespace meshfrac
