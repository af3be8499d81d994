#include <meshfrac/shell/shell_dofs.h>
#include <meshfrac/shell/shell_element.h>

namespace meshfrac
{
  namespace Shell
  {
    using namespace dealii;

    std::vector<unsigned int>
    element_dof_order(const FiniteElement<2, 3> &fe)
    {
      std::vector<unsigned int> order(fe.n_dofs_per_cell());
      for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
        {
          const auto [component, vertex] = fe.system_to_component_index(i);
          order[i] = vertex * ShellElement::dofs_per_node + component;
        }
      return order;
    }



    std::vector<types::global_dof_index>
    element_dofs(const DoFHandler<2, 3>                          &dof_handler,
                 const Triangulation<2, 3>::active_cell_iterator &cell,
                 const std::vector<unsigned int>                 &order)
    {
      std::vector<types::global_dof_index> cell_dofs(order.size());
      typename DoFHandler<2, 3>::active_cell_iterator(
        &cell->get_triangulation(), cell->level(), cell->index(), &dof_handler)
        ->get_dof_indices(cell_dofs);
      std::vector<types::global_dof_index> dofs(order.size());
      for (unsigned int i = 0; i < cell_dofs.size(); ++i)
        dofs[order[i]] = cell_dofs[i];
      return dofs;
    }
  } // namespace Shell
} // namespace meshfrac
