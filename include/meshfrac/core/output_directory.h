#ifndef meshfrac_core_output_directory_h
#define meshfrac_core_output_directory_h

#include <deal.II/base/parameter_handler.h>

#include <filesystem>

namespace meshfrac
{
  /**
   * Make @p directory ready for a run (call on one rank): create it, remove
   * a summary.json of an earlier run (so that it cannot pass for this run's
   * result) and write the parameters as used to parameters.prm. Throws an
   * InputError naming the "Output directory" entry if that fails.
   */
  void
  prepare_output_directory(const std::filesystem::path  &directory,
                           const dealii::ParameterHandler &prm);

  /**
   * Record in the existing @p directory that a run goes on with the
   * parameters @p prm (call on one rank): remove its summary.json and write
   * @p prm to parameters.prm. Throws an InputError naming the directory if
   * that fails.
   */
  void
  record_parameters(const std::filesystem::path    &directory,
                    const dealii::ParameterHandler &prm);
} // namespace meshfrac

#endif
