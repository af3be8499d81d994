#include <algorithm>
#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/shared_tria.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/numerics/data_out.h>
#include <fstream>
#include <limits>
#include <meshfrac/material/material_point_state.h>
#include <meshfrac/shell/mid_surface_locator.h>
#include <meshfrac/shell/nodal_constraints.h>
#include <meshfrac/shell/shell_dofs.h>
#include <meshfrac/shell/shell_elasticity.h>
#include <meshfrac/shell/shell_static_solver.h>
#include <meshfrac/shell/solution_series.h>
#include <sstream>
#include <stdexcept>

namespace meshfrac
{
  namespace Shell
  {
    using namespace dealii;
    using Shell::ShellElement;

    ShellStaticSolver::ShellStaticSolver(
      const Triangulation<2, 3>                 &triangulation,
      const Shell::ShellSection                 &section,
      const Shell::ShellModel::DirectorFunction &director)
      : triangulation(triangulation)
      , model(triangulation, section, director)
      , fe(FE_Q<2, 3>(1), ShellElement::dofs_per_node)
      , dof_handler(triangulation)
    {
      dof_handler.distribute_dofs(fe);
      element_index = Shell::element_dof_order(fe);
    }



    void
    ShellStaticSolver::fix_displacement(const Predicate         &where,
                                        const DirectionFunction &d)
    {
      displacement_conditions.push_back({where, d});
    }



    void
    ShellStaticSolver::fix_displacement(const Predicate    &where,
                                        const Tensor<1, 3> &direction)
    {
      fix_displacement(where,
                       [direction](const Point<3> &) { return direction; });
    }



    void
    ShellStaticSolver::fix_rotation(const Predicate         &where,
                                    const DirectionFunction &axis)
    {
      rotation_conditions.push_back({where, axis});
    }



    void
    ShellStaticSolver::fix_rotation(const Predicate    &where,
                                    const Tensor<1, 3> &axis)
    {
      fix_rotation(where, [axis](const Point<3> &) { return axis; });
    }



    void
    ShellStaticSolver::add_surface_load(const Shell::SurfaceLoad &load)
    {
      surface_loads.push_back(load);
    }



    void
    ShellStaticSolver::add_point_load(const Point<3>     &point,
                                      const Tensor<1, 3> &force)
    {
      point_loads[find_vertex(point)] += force;
    }



    unsigned int
    ShellStaticSolver::find_vertex(const Point<3> &point) const
    {
      const auto  &vertices = triangulation.get_vertices();
      const auto  &used     = triangulation.get_used_vertices();
      unsigned int best     = numbers::invalid_unsigned_int;
      double       distance = std::numeric_limits<double>::max();
      for (unsigned int i = 0; i < vertices.size(); ++i)
        if (used[i] && vertices[i].distance(point) < distance)
          {
            best     = i;
            distance = vertices[i].distance(point);
          }
      const double extent = GridTools::diameter(triangulation);
      if (!(distance <= 1e-8 * extent))
        {
          std::ostringstream message;
          message << "no vertex of the shell mesh at (" << point
                  << "); the nearest is " << distance << " away";
          throw std::runtime_error(message.str());
        }
      return best;
    }



    std::vector<types::global_dof_index>
    ShellStaticSolver::element_dofs(const CellIterator &cell) const
    {
      return Shell::element_dofs(dof_handler, cell, element_index);
    }



    Shell::ElementValues
    ShellStaticSolver::element_values(const CellIterator &cell) const
    {
      const auto           dofs = element_dofs(cell);
      Shell::ElementValues values;
      for (unsigned int k = 0; k < ShellElement::n_dofs; ++k)
        values[k] = solution[dofs[k]];
      return values;
    }



    void
    ShellStaticSolver::make_constraints(const IndexSet &relevant)
    {
      constraints.clear();
      constraints.reinit(relevant);
      const auto       &vertices = triangulation.get_vertices();
      std::vector<bool> done(vertices.size(), false);
      for (const auto &cell : triangulation.active_cell_iterators())
        for (unsigned int v = 0; v < ShellElement::n_nodes; ++v)
          {
            const unsigned int vertex = cell->vertex_index(v);
            if (done[vertex])
              continue;
            done[vertex]     = true;
            const auto dofs  = element_dofs(cell);
            const auto first = dofs.begin() + v * ShellElement::dofs_per_node;
            if (!relevant.is_element(*first))
              continue;
            const Point<3>                  &x     = vertices[vertex];
            const Shell::DirectorFrame      &frame = model.frame(vertex);
            std::vector<std::vector<double>> translation_rows, rotation_rows;
            for (const auto &condition : displacement_conditions)
              if (condition.where(x))
                {
                  const Tensor<1, 3> d = condition.direction(x);
                  translation_rows.push_back({d[0], d[1], d[2]});
                }
            for (const auto &condition : rotation_conditions)
              if (condition.where(x))
                {
                  const Tensor<1, 3> axis = condition.direction(x);
                  rotation_rows.push_back({frame.v1 * axis, frame.v2 * axis});
                }
            Shell::add_nodal_constraints(translation_rows,
                                         {first, first + 3},
                                         constraints);
            Shell::add_nodal_constraints(rotation_rows,
                                         {first + 3, first + 5},
                                         constraints);
          }
      constraints.close();
    }



    ShellStaticReport
    ShellStaticSolver::solve()
    {
      const MPI_Comm  comm  = triangulation.get_communicator();
      const IndexSet &owned = dof_handler.locally_owned_dofs();
      const IndexSet  relevant =
        DoFTools::extract_locally_relevant_dofs(dof_handler);
      make_constraints(relevant);

      DynamicSparsityPattern dsp(relevant);
      DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false);
      SparsityTools::distribute_sparsity_pattern(dsp, owned, comm, relevant);
      TrilinosWrappers::SparseMatrix matrix;
      matrix.reinit(owned, owned, dsp, comm);
      TrilinosWrappers::MPI::Vector rhs(owned, comm), x(owned, comm);

      // Each point load goes with the first cell (in the order of all ranks)
      // that has its vertex.
      std::map<unsigned int, std::vector<std::pair<unsigned int, Tensor<1, 3>>>>
        cell_point_loads;
      {
        std::map<unsigned int, Tensor<1, 3>> unassigned = point_loads;
        for (const auto &cell : triangulation.active_cell_iterators())
          for (unsigned int v = 0; v < ShellElement::n_nodes; ++v)
            {
              const auto load = unassigned.find(cell->vertex_index(v));
              if (load != unassigned.end())
                {
                  cell_point_loads[cell->active_cell_index()].emplace_back(
                    v, load->second);
                  unassigned.erase(load);
                }
            }
      }

      const SymmetricTensor<4, 3> C =
        Shell::plane_stress_elasticity(model.section().youngs_modulus,
                                       model.section().poissons_ratio,
                                       model.section().shear_correction);
      const unsigned int                   n      = fe.n_dofs_per_cell();
      double                               volume = 0;
      FullMatrix<double>                   cell_matrix(n, n);
      Vector<double>                       cell_rhs(n);
      std::vector<types::global_dof_index> cell_dofs(n);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const ShellElement       element = model.element(cell);
            const FullMatrix<double> K =
              Shell::element_stiffness(element,
                                       C,
                                       model.section().n_thickness_points);
            volume += Shell::element_volume(element,
                                            model.section().n_thickness_points);
            Vector<double> f(ShellElement::n_dofs);
            for (const auto &load : surface_loads)
              f += Shell::element_surface_load(element, load);
            const auto loads = cell_point_loads.find(cell->active_cell_index());
            if (loads != cell_point_loads.end())
              for (const auto &[v, force] : loads->second)
                for (unsigned int d = 0; d < 3; ++d)
                  f[v * ShellElement::dofs_per_node + d] += force[d];
            for (unsigned int i = 0; i < n; ++i)
              {
                cell_rhs[i] = f[element_index[i]];
                for (unsigned int j = 0; j < n; ++j)
                  cell_matrix(i, j) = K(element_index[i], element_index[j]);
              }
            cell->get_dof_indices(cell_dofs);
            constraints.distribute_local_to_global(
              cell_matrix, cell_rhs, cell_dofs, matrix, rhs);
          }
      matrix.compress(VectorOperation::add);
      rhs.compress(VectorOperation::add);

      SolverControl                  control(1, 0);
      TrilinosWrappers::SolverDirect direct(
        control,
        TrilinosWrappers::SolverDirect::AdditionalData(false, "Amesos_Klu"));
      direct.solve(matrix, x, rhs);

      ShellStaticReport report;
      report.solver = "direct (Amesos KLU)";
      TrilinosWrappers::MPI::Vector residual(owned, comm);
      matrix.residual(residual, x, rhs);
      report.relative_residual =
        rhs.l2_norm() > 0 ? residual.l2_norm() / rhs.l2_norm() : 0;
      report.strain_energy = 0.5 * matrix.matrix_norm_square(x);
      constraints.distribute(x);

      Vector<double> mine(dof_handler.n_dofs());
      for (const auto i : owned)
        mine[i] = x[i];
      solution.reinit(dof_handler.n_dofs());
      Utilities::MPI::sum(mine, comm, solution);

      report.material_volume = Utilities::MPI::sum(volume, comm);
      report.n_quadrature_points =
        triangulation.n_active_cells() *
        Shell::shell_quadrature(model.section().n_thickness_points).size();
      report.n_dofs                    = dof_handler.n_dofs();
      report.n_cells                   = triangulation.n_active_cells();
      unsigned long long n_constrained = 0;
      for (const auto i : owned)
        n_constrained += constraints.is_constrained(i);
      report.n_constrained_dofs = Utilities::MPI::sum(n_constrained, comm);
      return report;
    }



    Tensor<1, 3>
    ShellStaticSolver::vertex_displacement(const Point<3> &point) const
    {
      const unsigned int vertex = find_vertex(point);
      for (const auto &cell : triangulation.active_cell_iterators())
        for (unsigned int v = 0; v < ShellElement::n_nodes; ++v)
          if (cell->vertex_index(v) == vertex)
            {
              const auto   values = element_values(cell);
              Tensor<1, 3> u;
              for (unsigned int d = 0; d < 3; ++d)
                u[d] = values[v * ShellElement::dofs_per_node + d];
              return u;
            }
      Assert(false, ExcInternalError());
      return {};
    }



    std::pair<ShellStaticSolver::CellIterator, Point<2>>
    ShellStaticSolver::locate(const Point<3> &point) const
    {
      return Shell::locate_on_mid_surface(model, point);
    }



    Tensor<2, 3>
    ShellStaticSolver::displacement_gradient(const CellIterator &cell,
                                             const Point<2>     &rs,
                                             const double        t) const
    {
      return Shell::displacement_gradient(
        model.element(cell), element_values(cell), rs[0], rs[1], t);
    }



    SymmetricTensor<2, 3>
    ShellStaticSolver::local_stress(const CellIterator &cell,
                                    const Point<2>     &rs,
                                    const double        t) const
    {
      return Shell::plane_stress_elasticity(model.section().youngs_modulus,
                                            model.section().poissons_ratio,
                                            model.section().shear_correction) *
             Shell::local_strain(
               model.element(cell), element_values(cell), rs[0], rs[1], t);
    }



    void
    ShellStaticSolver::write_solution(const std::string &directory,
                                      const double       time,
                                      const double       temperature) const
    {
      const Shell::CellFields fields = Shell::elastic_cell_fields(
        model,
        Shell::plane_stress_elasticity(model.section().youngs_modulus,
                                       model.section().poissons_ratio,
                                       model.section().shear_correction),
        [this](const CellIterator &cell) { return element_values(cell); },
        temperature);
      Shell::SolutionSeries(directory, triangulation.get_communicator())
        .write(
          time, dof_handler, solution, Vector<double>(solution.size()), fields);
    }
  } // namespace Shell
} // namespace meshfrac
