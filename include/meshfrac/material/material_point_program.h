#ifndef meshfrac_material_material_point_program_h
#define meshfrac_material_material_point_program_h

#include <deal.II/base/parameter_handler.h>
#include <string>

namespace meshfrac
{
  namespace Material
  {
    /**
     * The executable meshfrac-material (architecture.md): subsection
     * Material, subsection Loading path and the entry Output file; runs a
     * MaterialPointDriver and writes its CSV. The two functions are the
     * ProgramDescription of run_program().
     */
    namespace MaterialPointProgram
    {
      /// Declare every entry of meshfrac-material in @p prm.
      void
      declare_parameters(dealii::ParameterHandler &prm);

      /**
       * Parse and validate @p prm (read from @p parameter_file) and run.
       * Throws InputError on bad input.
       */
      void
      run(dealii::ParameterHandler &prm, const std::string &parameter_file);
    } // namespace MaterialPointProgram
  }   // namespace Material
} // namespace meshfrac

#endif
