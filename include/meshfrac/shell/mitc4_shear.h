#ifndef meshfrac_shell_mitc4_shear_h
#define meshfrac_shell_mitc4_shear_h

#include <meshfrac/shell/shell_element.h>

namespace meshfrac
{
  namespace Shell
  {
    /**
     * The covariant strains of each degree of freedom of @p element at
     * (r, s, t) with the transverse shear components replaced by the
     * assumed natural strains of the MITC4 element (Dvorkin and Bathe,
     * Eng. Comput. 1, 1984): eps_rt is interpolated linearly in s between
     * its values at the tying points (0, -1, t) and (0, 1, t), eps_st
     * linearly in r between (-1, 0, t) and (1, 0, t). This removes shear
     * locking of the bilinear element: a pure bending mode then has no
     * transverse shear strain. The in-plane components and eps_tt are those
     * of ShellElement::covariant_strains().
     */
    ShellElement::PerDof<dealii::SymmetricTensor<2, 3>>
    mitc4_covariant_strains(const ShellElement &element,
                            double              r,
                            double              s,
                            double              t);
  } // namespace Shell
} // namespace meshfrac

#endif
