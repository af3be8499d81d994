#include <meshfrac/shell/shell_elasticity.h>

namespace meshfrac
{
  namespace Shell
  {
    dealii::SymmetricTensor<4, 3>
    plane_stress_elasticity(const double youngs_modulus,
                            const double poissons_ratio,
                            const double shear_correction)
    {
      const double                  E = youngs_modulus, nu = poissons_ratio;
      const double                  G = E / (2 * (1 + nu));
      dealii::SymmetricTensor<4, 3> C;
      C[0][0][0][0] = C[1][1][1][1] = E / (1 - nu * nu);
      C[0][0][1][1] = C[1][1][0][0] = nu * E / (1 - nu * nu);
      // SymmetricTensor<4> has the minor symmetries only: C[0][0][1][1] and
      // C[1][1][0][0] are separate entries, C[0][1][0][1] stands for all
      // four index orders of 1212 (so that (C : eps)_12 = 2 C_1212 eps_12).
      C[0][1][0][1] = G;
      C[0][2][0][2] = C[1][2][1][2] = shear_correction * G;
      return C;
    }
  } // namespace Shell
} // namespace meshfrac
