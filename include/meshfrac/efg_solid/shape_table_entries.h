#ifndef meshfrac_efg_solid_shape_table_entries_h
#define meshfrac_efg_solid_shape_table_entries_h

#include <meshfrac/efg/shape_table.h>

namespace meshfrac
{
  namespace EFGSolid
  {
    /**
     * Call @p f(local particle, N, Grad N, point index) for the entries of
     * group @p g of @p table, point by point in table order.
     */
    template <typename Function>
    inline void
    for_each_entry(const EFG::ShapeTable<3> &table,
                   const unsigned int        g,
                   const Function           &f)
    {
      const unsigned int *particles =
        table.group_particles.data() + table.group_particle_start[g];
      for (unsigned int q = table.group_point_start[g];
           q < table.group_point_start[g + 1];
           ++q)
        for (unsigned int e = table.entry_start[q];
             e < table.entry_start[q + 1];
             ++e)
          f(particles[table.entry_local[e]],
            table.values[e],
            table.gradients[e],
            q);
    }
  } // namespace EFGSolid
} // namespace meshfrac

#endif
