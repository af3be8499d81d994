#ifndef meshfrac_shell_shell_section_h
#define meshfrac_shell_shell_section_h

#include <deal.II/base/types.h>
#include <map>
#include <meshfrac/core/input_error.h>
#include <string>

namespace meshfrac
{
  namespace Shell
  {
    /**
     * The section of the shell: isotropic linear elastic constants (the
     * material of the static solver; the explicit solver takes its
     * material from a Material::MaterialModel and these constants for its
     * stable time step only), thickness by material id of the mid-surface
     * cells, and the numbers of its integration.
     */
    struct ShellSection
    {
      /// Young's modulus [Pa].
      double youngs_modulus = 69e9;
      /// Poisson's ratio.
      double poissons_ratio = 0.33;
      /// Thickness of the cells of each material id.
      std::map<dealii::types::material_id, double> thicknesses;
      /// Gauss points through the thickness at each in-plane point.
      unsigned int n_thickness_points = 5;
      /// Transverse shear correction factor.
      double shear_correction = 5. / 6.;

      /// The thickness of cells with @p material_id; throws if none is set.
      double
      thickness(const dealii::types::material_id material_id) const
      {
        const auto entry = thicknesses.find(material_id);
        require_input(entry != thicknesses.end(),
                      "the shell mid-surface mesh has cells of material id " +
                        std::to_string(material_id) +
                        ", for which no thickness is set");
        return entry->second;
      }
    };
  } // namespace Shell
} // namespace meshfrac

#endif
