#include <meshfrac/application/program.h>
#include <meshfrac/loading/detonation_run.h>

int
main(int argc, char **argv)
{
  return meshfrac::run_program(
    argc,
    argv,
    {"meshfrac-detonation",
     "the wall-pressure history of a detonation in a closed rigid tube "
     "(CJ state, 1D reactive Euler solver), for Loading/Model = pressure table",
     &meshfrac::Loading::declare_detonation_parameters,
     &meshfrac::Loading::run_detonation,
     {}});
}
