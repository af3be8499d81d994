#include <filesystem>
#include <meshfrac/core/input_error.h>
#include <meshfrac/material/loading_path_parameters.h>
#include <meshfrac/material/material_parameters.h>
#include <meshfrac/material/material_point_driver.h>
#include <meshfrac/material/material_point_program.h>

namespace meshfrac
{
  namespace Material
  {
    namespace MaterialPointProgram
    {
      void
      declare_parameters(dealii::ParameterHandler &prm)
      {
        prm.declare_entry("Output file",
                          "material_point.csv",
                          dealii::Patterns::FileName(
                            dealii::Patterns::FileName::output),
                          "CSV file with the columns time, strain, stress, "
                          "equivalent_plastic_strain, temperature (relative "
                          "to the working directory; its directory must "
                          "exist).");
        MaterialParameters::declare(prm);
        LoadingPathParameters::declare(prm);
      }



      void
      run(dealii::ParameterHandler &prm, const std::string & /*parameter_file*/)
      {
        MaterialParameters material;
        material.parse(prm);
        LoadingPathParameters path;
        path.parse(prm);

        const std::string output_file = prm.get("Output file");
        require_input(!output_file.empty(), "Output file must not be empty");
        const std::filesystem::path directory =
          std::filesystem::path(output_file).parent_path();
        require_input(directory.empty() ||
                        std::filesystem::is_directory(directory),
                      "Output file = " + output_file + ": the directory " +
                        directory.string() + " does not exist");

        write_material_point_csv(MaterialPointDriver(material, path).run(),
                                 output_file);
      }
    } // namespace MaterialPointProgram
  }   // namespace Material
} // namespace meshfrac
