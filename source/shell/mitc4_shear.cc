#include <meshfrac/shell/mitc4_shear.h>

namespace meshfrac
{
  namespace Shell
  {
    ShellElement::PerDof<dealii::SymmetricTensor<2, 3>>
    mitc4_covariant_strains(const ShellElement &element,
                            const double        r,
                            const double        s,
                            const double        t)
    {
      auto       strains = element.covariant_strains(r, s, t);
      const auto lower_r = element.covariant_strains(0, -1, t);
      const auto upper_r = element.covariant_strains(0, 1, t);
      const auto lower_s = element.covariant_strains(-1, 0, t);
      const auto upper_s = element.covariant_strains(1, 0, t);
      for (unsigned int k = 0; k < ShellElement::n_dofs; ++k)
        {
          strains[k][0][2] =
            0.5 * (1 - s) * lower_r[k][0][2] + 0.5 * (1 + s) * upper_r[k][0][2];
          strains[k][1][2] =
            0.5 * (1 - r) * lower_s[k][1][2] + 0.5 * (1 + r) * upper_s[k][1][2];
        }
      return strains;
    }
  } // namespace Shell
} // namespace meshfrac
