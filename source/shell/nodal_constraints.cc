#include <cmath>
#include <meshfrac/shell/nodal_constraints.h>

namespace meshfrac
{
  namespace Shell
  {
    void
    add_nodal_constraints(
      std::vector<std::vector<double>>                    rows,
      const std::vector<dealii::types::global_dof_index> &dofs,
      dealii::AffineConstraints<double>                  &constraints)
    {
      const unsigned int m       = dofs.size();
      double             largest = 0;
      for (const auto &row : rows)
        for (const double entry : row)
          largest = std::max(largest, std::abs(entry));
      if (largest == 0)
        return;

      std::vector<bool>         pivot_column(m, false);
      std::vector<unsigned int> pivots;
      for (unsigned int rank = 0; rank < std::min<std::size_t>(m, rows.size());
           ++rank)
        {
          // Full pivoting over the rows and columns not yet used.
          unsigned int pr = rank, pc = 0;
          double       best = 0;
          for (unsigned int i = rank; i < rows.size(); ++i)
            for (unsigned int j = 0; j < m; ++j)
              if (!pivot_column[j] && std::abs(rows[i][j]) > best)
                {
                  best = std::abs(rows[i][j]);
                  pr   = i;
                  pc   = j;
                }
          if (best <= 1e-10 * largest)
            break;
          std::swap(rows[rank], rows[pr]);
          const double p = rows[rank][pc];
          for (double &entry : rows[rank])
            entry /= p;
          for (unsigned int i = 0; i < rows.size(); ++i)
            if (i != rank)
              {
                const double factor = rows[i][pc];
                for (unsigned int j = 0; j < m; ++j)
                  rows[i][j] -= factor * rows[rank][j];
              }
          pivot_column[pc] = true;
          pivots.push_back(pc);
        }

      for (unsigned int i = 0; i < pivots.size(); ++i)
        {
          constraints.add_line(dofs[pivots[i]]);
          for (unsigned int j = 0; j < m; ++j)
            if (!pivot_column[j] && rows[i][j] != 0)
              constraints.add_entry(dofs[pivots[i]], dofs[j], -rows[i][j]);
        }
    }
  } // namespace Shell
} // namespace meshfrac
