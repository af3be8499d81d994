#ifndef meshfrac_shell_shell_dofs_h
#define meshfrac_shell_shell_dofs_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe.h>
#include <vector>

namespace meshfrac
{
  namespace Shell
  {
    /**
     * ShellElement's index (5 node + component) of each cell dof of the
     * FESystem(FE_Q<2,3>(1)^5) @p fe.
     */
    std::vector<unsigned int>
    element_dof_order(const dealii::FiniteElement<2, 3> &fe);

    /**
     * The global dofs of @p cell (a cell of @p dof_handler's triangulation)
     * in ShellElement's order (@p order from element_dof_order()).
     */
    std::vector<dealii::types::global_dof_index>
    element_dofs(const dealii::DoFHandler<2, 3> &dof_handler,
                 const dealii::Triangulation<2, 3>::active_cell_iterator &cell,
                 const std::vector<unsigned int> &order);
  } // namespace Shell
} // namespace meshfrac

#endif
