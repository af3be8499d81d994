#include <algorithm>
#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/lac/lapack_full_matrix.h>
#include <limits>
#include <meshfrac/shell/shell_dofs.h>
#include <meshfrac/shell/shell_elasticity.h>
#include <meshfrac/solvers/shell_explicit_system.h>

namespace meshfrac
{
  namespace Solvers
  {
    using namespace dealii;
    using Shell::ShellElement;

    namespace
    {
      /**
       * The largest eigenvalue omega^2 of M^-1 K for the element stiffness
       * @p K and diagonal mass @p m (all positive).
       */
      double
      largest_eigenvalue(const FullMatrix<double> &K, const Vector<double> &m)
      {
        const unsigned int       n = K.m();
        LAPACKFullMatrix<double> A(n, n);
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < n; ++j)
            A(i, j) = K(i, j) / std::sqrt(m[i] * m[j]);
        A.compute_eigenvalues();
        double largest = 0;
        for (unsigned int i = 0; i < n; ++i)
          largest = std::max(largest, A.eigenvalue(i).real());
        return largest;
      }
    } // namespace



    ShellExplicitSystem::ShellExplicitSystem(
      const Triangulation<2, 3>                 &triangulation,
      const Shell::ShellSection                 &section,
      const double                               density,
      const Shell::ShellModel::DirectorFunction &director,
      const PressureFunction                    &pressure)
      : triangulation(triangulation)
      , shell_model(triangulation, section, director)
      , density(density)
      , pressure(pressure)
      , C(Shell::plane_stress_elasticity(section.youngs_modulus,
                                         section.poissons_ratio,
                                         section.shear_correction))
      , fe(FE_Q<2, 3>(1), ShellElement::dofs_per_node)
      , dof_handler(triangulation)
    {
      dof_handler.distribute_dofs(fe);
      initialize_vector(mass);
      initialize_vector(ghosted_u);

      const auto order          = Shell::element_dof_order(fe);
      double     largest_omega2 = 0;
      const auto n_points       = section.n_thickness_points;
      cell_index.assign(triangulation.n_active_cells(),
                        numbers::invalid_unsigned_int);
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const ShellElement element = shell_model.element(cell);
            CellData           data;
            data.cell      = cell;
            data.dofs      = Shell::element_dofs(dof_handler, cell, order);
            data.stiffness = Shell::element_stiffness(element, C, n_points);
            data.volume    = Shell::element_volume(element, n_points);
            const Vector<double> m =
              Shell::element_lumped_mass(element, density, n_points);
            for (unsigned int k = 0; k < ShellElement::n_dofs; ++k)
              mass[data.dofs[k]] += m[k];
            largest_omega2 =
              std::max(largest_omega2, largest_eigenvalue(data.stiffness, m));
            // The force of a unit pressure at each mid-surface point.
            for (const auto &point : Shell::surface_points(element))
              {
                data.load_points.push_back(point.position);
                ShellElement::PerDof<double> weights;
                for (unsigned int k = 0; k < ShellElement::n_dofs; ++k)
                  weights[k] =
                    (point.displacements[k] * point.normal) * point.area;
                data.load_weights.push_back(weights);
              }
            cell_index[cell->active_cell_index()] = cells.size();
            cells.push_back(std::move(data));
          }
      mass.compress(VectorOperation::add);
      const MPI_Comm comm = mass.get_mpi_communicator();
      critical_time_step =
        2 / std::sqrt(Utilities::MPI::max(largest_omega2, comm));
    }



    void
    ShellExplicitSystem::fix_displacement_component(
      const Predicate   &where,
      const unsigned int component)
    {
      for (const CellData &data : cells)
        for (unsigned int v = 0; v < ShellElement::n_nodes; ++v)
          {
            const auto dof =
              data.dofs[v * ShellElement::dofs_per_node + component];
            if (where(data.cell->vertex(v)) &&
                mass.locally_owned_elements().is_element(dof))
              constrained_dofs.push_back(dof);
          }
      std::sort(constrained_dofs.begin(), constrained_dofs.end());
      constrained_dofs.erase(std::unique(constrained_dofs.begin(),
                                         constrained_dofs.end()),
                             constrained_dofs.end());
    }



    void
    ShellExplicitSystem::initialize_vector(DistributedVector &vector) const
    {
      IndexSet relevant;
      DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
      vector.reinit(dof_handler.locally_owned_dofs(),
                    relevant,
                    triangulation.get_communicator());
    }



    const ShellExplicitSystem::CellData &
    ShellExplicitSystem::data(const CellIterator &cell) const
    {
      const unsigned int index = cell_index[cell->active_cell_index()];
      Assert(index != numbers::invalid_unsigned_int, ExcInternalError());
      return cells[index];
    }



    Shell::ElementValues
    ShellExplicitSystem::element_values(const CellIterator      &cell,
                                        const DistributedVector &vector) const
    {
      const auto          &dofs = data(cell).dofs;
      Shell::ElementValues values;
      for (unsigned int k = 0; k < ShellElement::n_dofs; ++k)
        values[k] = vector[dofs[k]];
      return values;
    }



    void
    ShellExplicitSystem::for_each_intact_cell(
      const DistributedVector                                 &vector,
      const std::function<void(const CellIterator &,
                               const ShellElement &,
                               const Shell::ElementValues &)> &visit) const
    {
      for (const CellData &data : cells)
        if (!data.eroded)
          visit(data.cell,
                shell_model.element(data.cell),
                element_values(data.cell, vector));
    }



    void
    ShellExplicitSystem::compute_forces(const double             time,
                                        const double             time_step,
                                        const DistributedVector &displacement,
                                        const DistributedVector &velocity,
                                        DistributedVector       &internal_force,
                                        DistributedVector       &external_force,
                                        double                  &plastic_work)
    {
      (void)time_step;
      (void)velocity;
      plastic_work = 0;
      ghosted_u.copy_locally_owned_data_from(displacement);
      ghosted_u.update_ghost_values();
      internal_force = 0;
      external_force = 0;
      Vector<double> u(ShellElement::n_dofs), f(ShellElement::n_dofs);
      for (const CellData &data : cells)
        if (!data.eroded)
          {
            for (unsigned int k = 0; k < ShellElement::n_dofs; ++k)
              u[k] = ghosted_u[data.dofs[k]];
            data.stiffness.vmult(f, u);
            for (unsigned int q = 0; q < data.load_points.size(); ++q)
              {
                const double p = pressure(data.load_points[q], time);
                for (unsigned int k = 0; k < ShellElement::n_dofs; ++k)
                  external_force[data.dofs[k]] += p * data.load_weights[q][k];
              }
            for (unsigned int k = 0; k < ShellElement::n_dofs; ++k)
              internal_force[data.dofs[k]] += f[k];
          }
      internal_force.compress(VectorOperation::add);
      external_force.compress(VectorOperation::add);
    }



    void
    ShellExplicitSystem::apply_constraints(
      DistributedVector &acceleration) const
    {
      for (const auto dof : constrained_dofs)
        acceleration[dof] = 0;
    }



    double
    ShellExplicitSystem::in_plane_time_step() const
    {
      const auto  &section = shell_model.section();
      const double c       = std::sqrt(
        section.youngs_modulus /
        (density * (1 - section.poissons_ratio * section.poissons_ratio)));
      double shortest = std::numeric_limits<double>::max();
      for (const CellData &data : cells)
        for (unsigned int l = 0; l < GeometryInfo<2>::lines_per_cell; ++l)
          shortest = std::min(shortest, data.cell->line(l)->diameter());
      return Utilities::MPI::min(shortest, triangulation.get_communicator()) /
             c;
    }



    unsigned int
    ShellExplicitSystem::erode_overstressed_cells(const double critical_stress)
    {
      constexpr unsigned int n_components =
        SymmetricTensor<2, 3>::n_independent_components;
      const Quadrature<3> quadrature =
        Shell::shell_quadrature(shell_model.section().n_thickness_points);
      Vector<double> u(ShellElement::n_dofs),
        stress(n_components * quadrature.size());
      unsigned int n_eroded = 0;
      for (CellData &data : cells)
        if (!data.eroded)
          {
            if (data.stress_matrix.m() == 0)
              data.stress_matrix = stress_matrix(data.cell, quadrature);
            for (unsigned int k = 0; k < ShellElement::n_dofs; ++k)
              u[k] = ghosted_u[data.dofs[k]];
            data.stress_matrix.vmult(stress, u);
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              {
                SymmetricTensor<2, 3> sigma;
                for (unsigned int i = 0; i < n_components; ++i)
                  sigma.access_raw_entry(i) = stress[n_components * q + i];
                if (eigenvalues(sigma)[0] >= critical_stress)
                  {
                    data.eroded = true;
                    ++n_eroded;
                    break;
                  }
              }
          }
      return n_eroded;
    }



    FullMatrix<double>
    ShellExplicitSystem::stress_matrix(const CellIterator  &cell,
                                       const Quadrature<3> &quadrature) const
    {
      constexpr unsigned int n_components =
        SymmetricTensor<2, 3>::n_independent_components;
      const ShellElement element = shell_model.element(cell);
      FullMatrix<double> S(n_components * quadrature.size(),
                           ShellElement::n_dofs);
      for (unsigned int q = 0; q < quadrature.size(); ++q)
        {
          const Point<3> &xi  = quadrature.point(q);
          const auto      eps = Shell::local_strains(element,
                                                2 * xi[0] - 1,
                                                2 * xi[1] - 1,
                                                2 * xi[2] - 1);
          for (unsigned int k = 0; k < ShellElement::n_dofs; ++k)
            {
              const SymmetricTensor<2, 3> sigma = C * eps[k];
              for (unsigned int i = 0; i < n_components; ++i)
                S(n_components * q + i, k) = sigma.access_raw_entry(i);
            }
        }
      return S;
    }



    unsigned long long
    ShellExplicitSystem::n_eroded_cells() const
    {
      const auto n = std::count_if(cells.begin(),
                                   cells.end(),
                                   [](const CellData &c) { return c.eroded; });
      return Utilities::MPI::sum<unsigned long long>(
        n, triangulation.get_communicator());
    }



    double
    ShellExplicitSystem::material_volume() const
    {
      double volume = 0;
      for (const CellData &data : cells)
        volume += data.volume;
      return Utilities::MPI::sum(volume, triangulation.get_communicator());
    }
  } // namespace Solvers
} // namespace meshfrac
