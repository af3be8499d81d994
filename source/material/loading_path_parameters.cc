#include <cmath>
#include <meshfrac/core/input_error.h>
#include <meshfrac/core/parameter_file.h>
#include <meshfrac/material/loading_path_parameters.h>

namespace meshfrac
{
  namespace Material
  {
    void
    LoadingPathParameters::declare(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      prm.enter_subsection("Loading path");
      {
        prm.declare_entry(
          "Type",
          "uniaxial stress",
          Selection("uniaxial stress|uniaxial strain|simple shear"),
          "Homogeneous deformation of the point: stretch along e1 with zero "
          "lateral stresses (uniaxial stress) or zero lateral strains "
          "(uniaxial strain); or simple shear F = I + gamma e1 (x) e2. The "
          "CSV column strain is the true axial strain ln(lambda) (the shear "
          "gamma for simple shear), stress the Cauchy stress sigma_11 "
          "(sigma_12), both in the frame that turns with the superposed "
          "spin.");
        prm.declare_entry("Strain rate",
                          "1e-3",
                          Double(),
                          "Constant true strain rate d ln(lambda)/dt, or "
                          "shear rate d gamma/dt for simple shear [1/s].");
        prm.declare_entry("Final strain",
                          "0.2",
                          Double(),
                          "True axial strain (shear gamma) at the end of the "
                          "path; negative for compression.");
        prm.declare_entry("Adiabatic",
                          "false",
                          Bool(),
                          "true: plastic work heats the point (Material/"
                          "Taylor-Quinney coefficient); false: isothermal "
                          "(the Taylor-Quinney coefficient is taken as 0).");
        prm.declare_entry("Rotation rate",
                          "0",
                          Double(),
                          "Rate of a rigid spin about e3 superposed on the "
                          "path [rad/s]; an objective model gives the same "
                          "curves for any value.");
        prm.declare_entry("Number of steps",
                          "2000",
                          Integer(1),
                          "Number of equal time steps along the path.");
      }
      prm.leave_subsection();
    }



    void
    LoadingPathParameters::parse(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Loading path");
      {
        const std::string name = prm.get("Type");
        type          = name == "uniaxial stress" ? Type::uniaxial_stress :
                        name == "uniaxial strain" ? Type::uniaxial_strain :
                                                    Type::simple_shear;
        strain_rate   = prm.get_double("Strain rate");
        final_strain  = prm.get_double("Final strain");
        adiabatic     = prm.get_bool("Adiabatic");
        rotation_rate = prm.get_double("Rotation rate");
        n_steps       = prm.get_integer("Number of steps");
      }
      prm.leave_subsection();
      require_input(strain_rate > 0,
                    describe_entry("Loading path/Strain rate", strain_rate) +
                      " must be positive");
      require_input(final_strain != 0 && std::abs(final_strain) <= 10,
                    describe_entry("Loading path/Final strain", final_strain) +
                      " must be non-zero and at most 10 in magnitude");
    }
  } // namespace Material
} // namespace meshfrac
