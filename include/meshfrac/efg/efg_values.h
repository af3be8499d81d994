#ifndef meshfrac_efg_efg_values_h
#define meshfrac_efg_efg_values_h

#include <deal.II/base/array_view.h>
#include <deal.II/base/geometry_info.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>
#include <meshfrac/efg/shape_table.h>
#include <vector>

namespace meshfrac
{
  namespace EFG
  {
    /**
     * The support of one evaluation point, pointing straight into a
     * ShapeTable: for k < n, the particle particle_indices[local[k]] of the
     * group (see EFGValues::particle_indices()) has N = values[k] and
     * Grad N = gradients[k]. No copy: this is the view for hot loops.
     */
    template <int dim>
    struct PointSupport
    {
      /// Number of particles in the support.
      unsigned int                  n;
      /// Their indices in the group's particles
      /// (EFGValues::particle_indices()).
      const unsigned int           *local;
      /// Their shape function values N.
      const double                 *values;
      /// Their shape function gradients Grad N.
      const dealii::Tensor<1, dim> *gradients;
    };

    /**
     * The FEValues of the EFG method: reinit() on a locally owned background
     * cell (for a table built by ShapeTable::reinit_cells()) or on a
     * boundary face (ShapeTable::reinit_boundary_faces()) gives the
     * quadrature points, JxW, normals, the cell's particles - the union of
     * the supports of its points, as local particle indices of the
     * ParticleSet - and the shape functions N_i, Grad N_i of these particles
     * at the points, i < n_particles().
     *
     * shape_value(i, q) and shape_grad(i, q) read a dense n_particles x
     * n_quadrature_points block, scattered from the table on first use after
     * reinit() (one member buffer, no allocation once it is large enough);
     * support(q) reads the sparse table itself and is what the explicit
     * solver's loops should use.
     */
    template <int dim>
    class EFGValues
    {
    public:
      /// The active cells of the background mesh.
      using cell_iterator =
        dealii::TriaActiveIterator<dealii::CellAccessor<dim, dim>>;

      /// Read the shape data of @p table, which must outlive this object.
      explicit EFGValues(const ShapeTable<dim> &table)
        : table(table)
      {
      }

      /// Select the group of a locally owned cell (cell table).
      void
      reinit(const cell_iterator &cell)
      {
        reinit_group(table.group(cell->active_cell_index()));
      }

      /// Select the group of a boundary face of an owned cell (face table).
      void
      reinit(const cell_iterator &cell, const unsigned int face)
      {
        reinit_group(table.group(dealii::GeometryInfo<dim>::faces_per_cell *
                                   cell->active_cell_index() +
                                 face));
      }

      /// Select group @p g of the table directly.
      void
      reinit_group(const unsigned int g)
      {
        Assert(g < table.n_groups(),
               dealii::ExcMessage("no shape data for this cell/face"));
        group       = g;
        first_point = table.group_point_start[g];
        n_points    = table.group_point_start[g + 1] - first_point;
        dense_valid = false;
      }

      /// Number of points of the selected group.
      unsigned int
      n_quadrature_points() const
      {
        return n_points;
      }

      /// Quadrature weight times Jacobian determinant at point @p q.
      double
      JxW(const unsigned int q) const
      {
        return table.JxW[first_point + q];
      }

      /// Position of point @p q.
      const dealii::Point<dim> &
      quadrature_point(const unsigned int q) const
      {
        return table.points[first_point + q];
      }

      /// Outward unit normal (face tables only).
      const dealii::Tensor<1, dim> &
      normal_vector(const unsigned int q) const
      {
        return table.normals[first_point + q];
      }

      /// Which shape functions point @p q has (MLS or a fallback).
      MLSStatus
      status(const unsigned int q) const
      {
        return table.status[first_point + q];
      }

      /// Number of particles with a nonzero shape function in this group.
      unsigned int
      n_particles() const
      {
        return table.group_particle_start[group + 1] -
               table.group_particle_start[group];
      }

      /// Their local particle indices (sorted).
      dealii::ArrayView<const unsigned int>
      particle_indices() const
      {
        return {table.group_particles.data() +
                  table.group_particle_start[group],
                n_particles()};
      }

      /// The sparse support of point @p q.
      PointSupport<dim>
      support(const unsigned int q) const
      {
        const unsigned int begin = table.entry_start[first_point + q];
        return {table.entry_start[first_point + q + 1] - begin,
                table.entry_local.data() + begin,
                table.values.data() + begin,
                table.gradients.data() + begin};
      }

      /// N_i at point q, i < n_particles().
      double
      shape_value(const unsigned int i, const unsigned int q) const
      {
        fill_dense();
        return dense_values[q * n_particles() + i];
      }

      /// Grad N_i at point q, i < n_particles().
      const dealii::Tensor<1, dim> &
      shape_grad(const unsigned int i, const unsigned int q) const
      {
        fill_dense();
        return dense_gradients[q * n_particles() + i];
      }

    private:
      void
      fill_dense() const
      {
        if (dense_valid)
          return;
        const unsigned int n = n_particles();
        dense_values.assign(n * n_points, 0.);
        dense_gradients.assign(n * n_points, dealii::Tensor<1, dim>());
        for (unsigned int q = 0; q < n_points; ++q)
          {
            const PointSupport<dim> s = support(q);
            for (unsigned int k = 0; k < s.n; ++k)
              {
                dense_values[q * n + s.local[k]]    = s.values[k];
                dense_gradients[q * n + s.local[k]] = s.gradients[k];
              }
          }
        dense_valid = true;
      }

      const ShapeTable<dim> &table;
      unsigned int           group       = 0;
      unsigned int           first_point = 0;
      unsigned int           n_points    = 0;

      mutable bool                                dense_valid = false;
      mutable std::vector<double>                 dense_values;
      mutable std::vector<dealii::Tensor<1, dim>> dense_gradients;
    };
  } // namespace EFG
} // namespace meshfrac

#endif
