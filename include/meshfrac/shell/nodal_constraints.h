#ifndef meshfrac_shell_nodal_constraints_h
#define meshfrac_shell_nodal_constraints_h

#include <deal.II/base/types.h>
#include <deal.II/lac/affine_constraints.h>
#include <vector>

namespace meshfrac
{
  namespace Shell
  {
    /**
     * Impose the homogeneous linear conditions sum_j rows[i][j] x_j = 0
     * (each row as long as @p dofs) on the unknowns x_j = @p dofs[j] of one
     * node - e.g. u . n = 0 for a symmetry plane with normal n on the three
     * translations, or the rotation about an axis on the two rotations -
     * as lines of @p constraints. The rows may be dependent and conflict
     * with none: they are brought to reduced row-echelon form (full
     * pivoting; rows below 1e-10 of the largest are dependent), and each
     * pivot unknown is expressed in the free ones. Rows of zero length (a
     * rotation about the director, which is no unknown) are ignored.
     */
    void
    add_nodal_constraints(
      std::vector<std::vector<double>>                    rows,
      const std::vector<dealii::types::global_dof_index> &dofs,
      dealii::AffineConstraints<double>                  &constraints);
  } // namespace Shell
} // namespace meshfrac

#endif
