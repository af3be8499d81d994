#include <meshfrac/core/input_error.h>
#include <meshfrac/core/parameter_file.h>
#include <meshfrac/material/material_parameters.h>

namespace meshfrac
{
  namespace Material
  {
    void
    MaterialParameters::declare(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      prm.enter_subsection("Material");
      {
        prm.declare_entry("Model", "Zhou viscoplastic",
                          Selection("elastic|Zhou viscoplastic"),
                          "Bulk model: isotropic elasticity, or the Zhou, Ravichandran "
                          "and Rosakis (1996) thermo-viscoplastic model.");
        prm.declare_entry("Young's modulus", "69e9", Double(),
                          "Young's modulus E0 at the reference temperature [Pa] (paper).");
        prm.declare_entry("Poisson's ratio", "0.33", Double(),
                          "Poisson's ratio nu0 at the reference temperature (paper).");
        prm.declare_entry("Density", "2719", Double(),
                          "Mass density in the reference configuration [kg/m^3] (paper).");
        prm.declare_entry("Yield stress", "275e6", Double(),
                          "Reference flow stress sigma0 [Pa] (paper; misprinted there as "
                          "GPa). Fracture uses Critical stress factor times this value.");
      }
      prm.leave_subsection();
    }



    void
    MaterialParameters::parse(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Material");
      {
        model          = prm.get("Model");
        youngs_modulus = prm.get_double("Young's modulus");
        poissons_ratio = prm.get_double("Poisson's ratio");
        density        = prm.get_double("Density");
        yield_stress   = prm.get_double("Yield stress");
      }
      prm.leave_subsection();
      require_input(youngs_modulus > 0,
                    describe_entry("Material/Young's modulus", youngs_modulus) +
                      " must be positive");
      require_input(poissons_ratio > -1 && poissons_ratio < 0.5,
                    describe_entry("Material/Poisson's ratio", poissons_ratio) +
                      " must lie in (-1, 0.5)");
      require_input(density > 0,
                    describe_entry("Material/Density", density) + " must be positive");
      require_input(yield_stress > 0,
                    describe_entry("Material/Yield stress", yield_stress) +
                      " must be positive");
    }
  } // namespace Material
} // namespace meshfrac
