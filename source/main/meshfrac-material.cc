#include <meshfrac/application/program.h>
#include <meshfrac/material/material_point_program.h>

int
main(int argc, char **argv)
{
  return meshfrac::run_program(
    argc,
    argv,
    {"meshfrac-material",
     "drives one material point along a homogeneous loading path and writes "
     "its stress-strain history as CSV",
     &meshfrac::Material::MaterialPointProgram::declare_parameters,
     &meshfrac::Material::MaterialPointProgram::run,
     {}});
}
