#ifndef meshfrac_shell_shell_elasticity_h
#define meshfrac_shell_shell_elasticity_h

#include <deal.II/base/symmetric_tensor.h>

namespace meshfrac
{
  namespace Shell
  {
    /**
     * The isotropic linear elastic stiffness of a shell lamina in its local
     * Cartesian frame (e_3 along the director) under plane stress
     * sigma_33 = 0: sigma_11 = E/(1 - nu^2) (eps_11 + nu eps_22) (and
     * alike), sigma_12 = 2 G eps_12, sigma_a3 = 2 k G eps_a3 with the shear
     * correction factor @p shear_correction (5/6 for the parabolic shear
     * stress of a homogeneous section); eps_33 does no work.
     */
    dealii::SymmetricTensor<4, 3>
    plane_stress_elasticity(double youngs_modulus,
                            double poissons_ratio,
                            double shear_correction = 5. / 6.);
  } // namespace Shell
} // namespace meshfrac

#endif
