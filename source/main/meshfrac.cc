#include <meshfrac/application/program.h>
#include <meshfrac/application/simulation.h>

int
main(int argc, char **argv)
{
  return meshfrac::run_program(
    argc,
    argv,
    {"meshfrac",
     "dynamic fracture of thin tubes with the element-free Galerkin method",
     &meshfrac::Simulation::declare_parameters,
     &meshfrac::Simulation::run_from_parameters,
     &meshfrac::Simulation::resume_from_parameters});
}
