#include <Amesos.h>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>
#include <deal.II/base/geometry_info.h>
#include <deal.II/base/timer.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <iomanip>
#include <meshfrac/core/parameter_file.h>
#include <meshfrac/efg/efg_values.h>
#include <meshfrac/efg_solid/efg_static_solver.h>
#include <meshfrac/geometry/boundary_ids.h>
#include <meshfrac/geometry/gauge_location.h>
#include <meshfrac/loading/pressure_history.h>
#include <meshfrac/material/material_point_state.h>
#include <meshfrac/postprocess/csv_writer.h>
#include <meshfrac/postprocess/patch_series.h>
#include <sstream>
#include <stdexcept>

namespace meshfrac
{
  namespace EFGSolid
  {
    using namespace dealii;
    constexpr int dim = EFGStaticSolver::dim;

    namespace
    {
      /// Number of rigid-body modes in 3D.
      constexpr unsigned int n_rigid = 6;

      /**
       * The rigid field k at x: translations e_k (k < 3), rotations
       * e_{k-3} x (x - centre) / length (k >= 3).
       */
      Tensor<1, dim>
      rigid_field(const unsigned int k,
                  const Point<dim>  &x,
                  const Point<dim>  &centre,
                  const double       length)
      {
        Tensor<1, dim> e;
        e[k % dim] = 1;
        if (k < dim)
          return e;
        return cross_product_3d(e, x - centre) / length;
      }

      /// The particle (global index, position) with the largest @p score.
      std::pair<double, Point<dim>>
      best_particle(const EFG::ParticleSet<dim>                     &particles,
                    const std::function<double(const Point<dim> &)> &score)
      {
        std::pair<double, Point<dim>> best(-std::numeric_limits<double>::max(),
                                           Point<dim>());
        for (unsigned int i = 0; i < particles.n_locally_owned(); ++i)
          best = std::max(
            best,
            std::make_pair(score(particles.position(i)), particles.position(i)),
            [](const auto &a, const auto &b) { return a.first < b.first; });
        std::vector<double> mine = {best.first,
                                    best.second[0],
                                    best.second[1],
                                    best.second[2]};
        const auto          all =
          Utilities::MPI::all_gather(particles.get_communicator(), mine);
        for (const auto &candidate : all)
          if (candidate[0] > best.first)
            best = {candidate[0],
                    Point<dim>(candidate[1], candidate[2], candidate[3])};
        return best;
      }

      /// MPI_MIN-reduced global index of the particle at @p x (one owner).
      types::global_dof_index
      particle_at(const EFG::ParticleSet<dim> &particles, const Point<dim> &x)
      {
        types::global_dof_index index =
          std::numeric_limits<types::global_dof_index>::max();
        for (unsigned int i = 0; i < particles.n_locally_owned(); ++i)
          if (particles.position(i) == x)
            index = particles.global_index(i);
        return Utilities::MPI::min(index, particles.get_communicator());
      }
    } // namespace



    EFGStaticSolver::EFGStaticSolver(
      const parallel::distributed::Triangulation<dim> &tria,
      const EFG::EFGParameters                        &parameters,
      const double                                     youngs_modulus,
      const double                                     poissons_ratio)
      : tria(tria)
      , parameters(parameters)
      , youngs_modulus(youngs_modulus)
      , lambda(youngs_modulus * poissons_ratio /
               ((1 + poissons_ratio) * (1 - 2 * poissons_ratio)))
      , mu(youngs_modulus / (2 * (1 + poissons_ratio)))
    {
      particle_set.build(tria, parameters);
    }



    EFGStaticSolver::~EFGStaticSolver() = default;



    void
    EFGStaticSolver::add_dirichlet(const types::boundary_id     boundary,
                                   const std::array<bool, dim> &components,
                                   const VectorFunction        &value)
    {
      dirichlet[boundary] = {components, value};
    }



    void
    EFGStaticSolver::add_traction(const types::boundary_id boundary,
                                  const TractionFunction  &traction)
    {
      tractions[boundary] = traction;
    }



    void
    EFGStaticSolver::set_body_force(const VectorFunction &force)
    {
      body_force = force;
    }



    SymmetricTensor<2, dim>
    EFGStaticSolver::stress(const Tensor<2, dim> &grad_u) const
    {
      const SymmetricTensor<2, dim> strain = symmetrize(grad_u);
      return lambda * trace(strain) * unit_symmetric_tensor<dim>() +
             2 * mu * strain;
    }



    /// The element matrix and vector of one group of points (a cell or a
    /// face) and the degrees of freedom of its particles.
    struct EFGStaticSolver::LocalSystem
    {
      std::vector<types::global_dof_index> dofs;
      FullMatrix<double>                   matrix;
      Vector<double>                       rhs;
    };



    void
    EFGStaticSolver::group_dofs(
      const EFG::EFGValues<dim>            &values,
      std::vector<types::global_dof_index> &dofs) const
    {
      dofs.clear();
      for (const unsigned int i : values.particle_indices())
        for (unsigned int c = 0; c < dim; ++c)
          dofs.push_back(particle_set.dof(i, c));
    }



    void
    EFGStaticSolver::start_local_system(const EFG::EFGValues<dim> &values,
                                        LocalSystem               &local) const
    {
      group_dofs(values, local.dofs);
      local.matrix.reinit(local.dofs.size(), local.dofs.size());
      local.rhs.reinit(local.dofs.size());
    }



    void
    EFGStaticSolver::initialize_matrix(EFG::EFGValues<dim> &cell_values,
                                       EFG::EFGValues<dim> &face_values)
    {
      TrilinosWrappers::SparsityPattern sparsity(
        particle_set.locally_owned_dofs(),
        particle_set.locally_owned_dofs(),
        particle_set.locally_relevant_dofs(),
        particle_set.get_communicator());
      std::vector<types::global_dof_index> dofs;
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell_values.reinit(cell);
            group_dofs(cell_values, dofs);
            constraints.add_entries_local_to_global(dofs, sparsity, false);
            for (const auto f : cell->face_indices())
              if (cell->face(f)->at_boundary() &&
                  dirichlet.count(cell->face(f)->boundary_id()))
                {
                  face_values.reinit(cell, f);
                  group_dofs(face_values, dofs);
                  constraints.add_entries_local_to_global(dofs,
                                                          sparsity,
                                                          false);
                }
          }
      // Every owned row holds its diagonal, also that of a particle that no
      // point sees (decouple_unseen_particles()).
      for (const auto dof : particle_set.locally_owned_dofs())
        sparsity.add(dof, dof);
      sparsity.compress();
      matrix.reinit(sparsity);
    }



    double
    EFGStaticSolver::traction_of(const Tensor<1, dim> &grad,
                                 const unsigned int    j,
                                 const Tensor<1, dim> &n,
                                 const unsigned int    i) const
    {
      return lambda * grad[j] * n[i] +
             mu * ((i == j ? grad * n : 0.) + grad[i] * n[j]);
    }



    void
    EFGStaticSolver::assemble_cell(const EFG::EFGValues<dim> &cell_values,
                                   LocalSystem               &local) const
    {
      for (unsigned int q = 0; q < cell_values.n_quadrature_points(); ++q)
        {
          const auto   s   = cell_values.support(q);
          const double JxW = cell_values.JxW(q);
          for (unsigned int a = 0; a < s.n; ++a)
            {
              const Tensor<1, dim> &ga = s.gradients[a];
              for (unsigned int b = 0; b < s.n; ++b)
                {
                  const Tensor<1, dim> &gb = s.gradients[b];
                  const double          gg = ga * gb;
                  for (unsigned int i = 0; i < dim; ++i)
                    for (unsigned int j = 0; j < dim; ++j)
                      local.matrix(dim * s.local[a] + i,
                                   dim * s.local[b] + j) +=
                        (lambda * ga[i] * gb[j] +
                         mu * (ga[j] * gb[i] + (i == j ? gg : 0.))) *
                        JxW;
                }
            }
          if (body_force)
            {
              const Tensor<1, dim> force =
                body_force(cell_values.quadrature_point(q));
              for (unsigned int a = 0; a < s.n; ++a)
                for (unsigned int i = 0; i < dim; ++i)
                  local.rhs(dim * s.local[a] + i) +=
                    s.values[a] * force[i] * JxW;
            }
        }
    }



    void
    EFGStaticSolver::assemble_face(const EFG::EFGValues<dim> &face_values,
                                   const TractionFunction    *traction,
                                   const DirichletCondition  *prescribed,
                                   const double               penalty,
                                   LocalSystem               &local) const
    {
      for (unsigned int q = 0; q < face_values.n_quadrature_points(); ++q)
        {
          const auto            s   = face_values.support(q);
          const double          JxW = face_values.JxW(q);
          const Point<dim>     &x   = face_values.quadrature_point(q);
          const Tensor<1, dim> &n   = face_values.normal_vector(q);
          if (traction)
            {
              const Tensor<1, dim> t = (*traction)(x, n);
              for (unsigned int a = 0; a < s.n; ++a)
                for (unsigned int i = 0; i < dim; ++i)
                  local.rhs(dim * s.local[a] + i) += s.values[a] * t[i] * JxW;
            }
          if (prescribed)
            add_nitsche_terms(s,
                              JxW,
                              n,
                              prescribed->components,
                              prescribed->value(x),
                              penalty,
                              local);
        }
    }



    void
    EFGStaticSolver::add_nitsche_terms(const EFG::PointSupport<dim> &s,
                                       const double                  JxW,
                                       const Tensor<1, dim>         &n,
                                       const std::array<bool, dim>  &mask,
                                       const Tensor<1, dim>         &g,
                                       const double                  penalty,
                                       LocalSystem &local) const
    {
      // Symmetric Nitsche on the prescribed components P:
      //  - (v, P sigma(u) n) - (P sigma(v) n, u) + penalty (P u, v)
      //  = - (P sigma(v) n, g) + penalty (P g, v).
      for (unsigned int a = 0; a < s.n; ++a)
        for (unsigned int i = 0; i < dim; ++i)
          {
            const unsigned int row = dim * s.local[a] + i;
            for (unsigned int k = 0; k < dim; ++k)
              if (mask[k])
                local.rhs(row) -=
                  traction_of(s.gradients[a], i, n, k) * g[k] * JxW;
            if (mask[i])
              local.rhs(row) += penalty * g[i] * s.values[a] * JxW;
            for (unsigned int b = 0; b < s.n; ++b)
              for (unsigned int j = 0; j < dim; ++j)
                {
                  double value = 0;
                  if (mask[i])
                    value -= s.values[a] * traction_of(s.gradients[b], j, n, i);
                  if (mask[j])
                    value -= s.values[b] * traction_of(s.gradients[a], i, n, j);
                  if (mask[i] && i == j)
                    value += penalty * s.values[a] * s.values[b];
                  local.matrix(row, dim * s.local[b] + j) += value * JxW;
                }
          }
    }



    void
    EFGStaticSolver::assemble(TrilinosWrappers::MPI::Vector &rhs)
    {
      EFG::EFGValues<dim> cell_values(cells), face_values(faces);
      initialize_matrix(cell_values, face_values);
      LocalSystem local;
      const auto  add_local = [&]() {
        constraints.distribute_local_to_global(local.matrix,
                                               local.dofs,
                                               matrix);
        rhs.add(local.dofs, local.rhs);
      };
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell_values.reinit(cell);
            start_local_system(cell_values, local);
            assemble_cell(cell_values, local);
            add_local();
            for (const auto f : cell->face_indices())
              {
                if (!cell->face(f)->at_boundary())
                  continue;
                const types::boundary_id id = cell->face(f)->boundary_id();
                const auto               traction   = tractions.find(id);
                const auto               prescribed = dirichlet.find(id);
                if (traction == tractions.end() &&
                    prescribed == dirichlet.end())
                  continue;
                face_values.reinit(cell, f);
                start_local_system(face_values, local);
                // h = |K| / |F|, the cell's extent normal to the face, from
                // the trace inequality |v|_F^2 <= C |F| / |K| |v|_K^2 (the
                // shortest edge of a thin-wall cell, the thickness, would
                // make the penalty on an end face too stiff by the aspect
                // ratio and the matrix needlessly ill-conditioned).
                const double penalty =
                  parameters.nitsche_penalty * youngs_modulus *
                  cell->face(f)->measure() / cell->measure();
                assemble_face(
                  face_values,
                  traction != tractions.end() ? &traction->second : nullptr,
                  prescribed != dirichlet.end() ? &prescribed->second : nullptr,
                  penalty,
                  local);
                add_local();
              }
          }
      matrix.compress(VectorOperation::add);
      rhs.compress(VectorOperation::add);
    }



    unsigned int
    EFGStaticSolver::decouple_unseen_particles()
    {
      const MPI_Comm            comm = particle_set.get_communicator();
      std::vector<unsigned int> unseen;
      double                    diagonal_sum = 0;
      for (unsigned int i = 0; i < particle_set.n_locally_owned(); ++i)
        {
          const double diagonal = matrix.diag_element(particle_set.dof(i, 0));
          if (diagonal == 0)
            unseen.push_back(i);
          diagonal_sum += diagonal;
        }
      const unsigned int n_unseen =
        Utilities::MPI::sum<unsigned int>(unseen.size(), comm);
      if (n_unseen == 0)
        return 0;
      const double mean_diagonal = Utilities::MPI::sum(diagonal_sum, comm) /
                                   (particle_set.n_global() - n_unseen);
      for (const unsigned int i : unseen)
        for (unsigned int d = 0; d < dim; ++d)
          matrix.set(particle_set.dof(i, d),
                     particle_set.dof(i, d),
                     mean_diagonal);
      matrix.compress(VectorOperation::insert);
      return n_unseen;
    }



    std::pair<Point<dim>, double>
    EFGStaticSolver::cloud_frame() const
    {
      const MPI_Comm comm = particle_set.get_communicator();
      Point<dim>     lower, upper;
      for (unsigned int d = 0; d < dim; ++d)
        {
          double lo = std::numeric_limits<double>::max(), hi = -lo;
          for (unsigned int i = 0; i < particle_set.n_locally_owned(); ++i)
            {
              lo = std::min(lo, particle_set.position(i)[d]);
              hi = std::max(hi, particle_set.position(i)[d]);
            }
          lower[d] = Utilities::MPI::min(lo, comm);
          upper[d] = Utilities::MPI::max(hi, comm);
        }
      return {0.5 * (lower + upper), lower.distance(upper)};
    }



    std::vector<TrilinosWrappers::MPI::Vector>
    EFGStaticSolver::free_rigid_modes()
    {
      const MPI_Comm comm         = particle_set.get_communicator();
      const auto [centre, length] = cloud_frame();

      // G_kl = int_{Gamma_D} (P r_k).(P r_l) dA: its null space is the set of
      // rigid modes the prescribed components leave free.
      FullMatrix<double>  gram(n_rigid, n_rigid);
      double              area = 0;
      EFG::EFGValues<dim> face_values(faces);
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const auto f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                dirichlet.count(cell->face(f)->boundary_id()))
              {
                const auto &mask =
                  dirichlet.at(cell->face(f)->boundary_id()).components;
                face_values.reinit(cell, f);
                for (unsigned int q = 0; q < face_values.n_quadrature_points();
                     ++q)
                  {
                    area += face_values.JxW(q);
                    for (unsigned int k = 0; k < n_rigid; ++k)
                      for (unsigned int l = 0; l < n_rigid; ++l)
                        {
                          const auto rk = rigid_field(
                            k, face_values.quadrature_point(q), centre, length);
                          const auto rl = rigid_field(
                            l, face_values.quadrature_point(q), centre, length);
                          for (unsigned int c = 0; c < dim; ++c)
                            if (mask[c])
                              gram(k, l) += rk[c] * rl[c] * face_values.JxW(q);
                        }
                  }
              }
      Utilities::MPI::sum(gram, comm, gram);
      area = Utilities::MPI::sum(area, comm);
      Eigen::Matrix<double, n_rigid, n_rigid> g;
      for (unsigned int k = 0; k < n_rigid; ++k)
        for (unsigned int l = 0; l < n_rigid; ++l)
          g(k, l) = gram(k, l);
      const Eigen::SelfAdjointEigenSolver<
        Eigen::Matrix<double, n_rigid, n_rigid>>
                                                     eigen(g);
      std::vector<Eigen::Matrix<double, n_rigid, 1>> free;
      for (unsigned int k = 0; k < n_rigid; ++k)
        if (eigen.eigenvalues()[k] <= 1e-10 * area)
          free.push_back(eigen.eigenvectors().col(k));
      if (free.empty())
        return {};

      // Three far-apart particles A, B, C (C farthest from the line AB).
      const Point<dim> a =
        best_particle(particle_set, [&](const Point<dim> &x) {
          return x.distance(centre);
        }).second;
      const Point<dim> b =
        best_particle(particle_set, [&](const Point<dim> &x) {
          return x.distance(a);
        }).second;
      const Point<dim> c =
        best_particle(particle_set, [&](const Point<dim> &x) {
          return cross_product_3d(x - a, b - a).norm();
        }).second;
      const std::array<Point<dim>, 3> anchors = {{a, b, c}};

      // Pick one coefficient component per free mode (pivoted QR on the
      // modes' values at the anchors) and fix it.
      Eigen::MatrixXd values(free.size(), 3 * dim);
      for (unsigned int m = 0; m < free.size(); ++m)
        for (unsigned int p = 0; p < 3; ++p)
          {
            Tensor<1, dim> u;
            for (unsigned int k = 0; k < n_rigid; ++k)
              u += free[m][k] * rigid_field(k, anchors[p], centre, length);
            for (unsigned int d = 0; d < dim; ++d)
              values(m, dim * p + d) = u[d];
          }
      const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(values);
      const IndexSet relevant = particle_set.locally_relevant_dofs();
      for (unsigned int m = 0; m < free.size(); ++m)
        {
          const unsigned int column = qr.colsPermutation().indices()[m];
          const types::global_dof_index dof =
            dim * particle_at(particle_set, anchors[column / dim]) +
            column % dim;
          if (relevant.is_element(dof))
            constraints.add_line(dof);
        }

      // The free modes as orthonormal coefficient vectors.
      std::vector<TrilinosWrappers::MPI::Vector> modes;
      for (const auto &mode : free)
        {
          TrilinosWrappers::MPI::Vector v(particle_set.locally_owned_dofs(),
                                          comm);
          for (unsigned int i = 0; i < particle_set.n_locally_owned(); ++i)
            {
              Tensor<1, dim> u;
              for (unsigned int k = 0; k < n_rigid; ++k)
                u += mode[k] *
                     rigid_field(k, particle_set.position(i), centre, length);
              for (unsigned int d = 0; d < dim; ++d)
                v[particle_set.dof(i, d)] = u[d];
            }
          v.compress(VectorOperation::insert);
          for (const auto &previous : modes)
            v.add(-(v * previous), previous);
          v /= v.l2_norm();
          modes.push_back(std::move(v));
        }
      return modes;
    }



    void
    EFGStaticSolver::initialize_amg(
      TrilinosWrappers::PreconditionAMG &amg) const
    {
      // Smoothed aggregation on 3x3 particle blocks ("PDE equations"; ML
      // would otherwise aggregate single components) with all six
      // rigid-body modes as near-null space (ML's default from
      // constant_modes would give the translations only). The EFG stencils
      // are wide (a few hundred couplings per row), so the aggregates are
      // large and the coarse space poor: the symmetric Gauss-Seidel smoother
      // needs 3-4 times fewer CG iterations than Chebyshev on the thin tube.
      TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
      amg_data.elliptic      = true;
      amg_data.smoother_type = "symmetric Gauss-Seidel";
      Teuchos::ParameterList              amg_list;
      std::unique_ptr<Epetra_MultiVector> no_constant_modes;
      amg_data.set_parameters(amg_list, no_constant_modes, matrix);
      Epetra_MultiVector rigid_modes(matrix.trilinos_matrix().DomainMap(),
                                     n_rigid);
      const auto [centre, length] = cloud_frame();
      for (unsigned int k = 0; k < n_rigid; ++k)
        for (unsigned int i = 0; i < particle_set.n_locally_owned(); ++i)
          {
            const Tensor<1, dim> r =
              rigid_field(k, particle_set.position(i), centre, length);
            for (unsigned int d = 0; d < dim; ++d)
              rigid_modes[k][dim * i + d] = r[d];
          }
      amg_list.set("PDE equations", dim);
      amg_list.set("null space: type", "pre-computed");
      amg_list.set("null space: dimension", static_cast<int>(n_rigid));
      amg_list.set("null space: vectors", rigid_modes.Values());
      amg.initialize(matrix, amg_list);
    }



    void
    EFGStaticSolver::solve_linear_system(
      const TrilinosWrappers::MPI::Vector &rhs,
      TrilinosWrappers::MPI::Vector       &solution,
      EFGStaticReport                     &report) const
    {
      const double norm = rhs.l2_norm();
      std::string  stopped_early;
      if (norm == 0)
        {
          report.solver = "none (zero load)";
          return;
        }
      if (rhs.size() <= parameters.direct_solver_limit)
        {
          // MUMPS (multifrontal) is several times faster than KLU on the
          // wide EFG stencils; KLU is always there.
          const std::string type =
            Amesos().Query("Amesos_Mumps") ? "Amesos_Mumps" : "Amesos_Klu";
          SolverControl                  unused;
          TrilinosWrappers::SolverDirect direct(
            unused,
            TrilinosWrappers::SolverDirect::AdditionalData(false, type));
          direct.solve(matrix, solution, rhs);
          report.solver     = "direct (" + type + ")";
          report.iterations = 1;
        }
      else
        {
          TrilinosWrappers::PreconditionAMG amg;
          initialize_amg(amg);
          SolverControl control(std::max<unsigned int>(1000, rhs.size() / 10),
                                parameters.solver_tolerance * norm);
          TrilinosWrappers::SolverCG cg(control);
          // A solve that stops early (iteration limit, AztecOO's loss of
          // precision) is reported by the residual check below.
          try
            {
              cg.solve(matrix, solution, rhs, amg);
            }
          catch (const SolverControl::NoConvergence &)
            {
            }
          catch (const ExcMessage &e)
            {
              // AztecOO's breakdown or loss of precision.
              std::ostringstream reason;
              e.print_info(reason);
              stopped_early = " (" + collapse_whitespace(reason.str()) + ")";
            }
          report.solver     = "CG + ML AMG";
          report.iterations = stopped_early.empty() ? control.last_step() : 0;
        }

      TrilinosWrappers::MPI::Vector residual(rhs);
      matrix.vmult(residual, solution);
      residual.sadd(-1., 1., rhs);
      report.relative_residual = residual.l2_norm() / norm;
      if (!(report.relative_residual <= parameters.solver_tolerance))
        {
          std::ostringstream message;
          message << "the static EFG solver (" << report.solver
                  << ") did not converge: relative residual "
                  << std::setprecision(3) << report.relative_residual
                  << (stopped_early.empty() ?
                        " after " + std::to_string(report.iterations) +
                          " iterations" :
                        stopped_early)
                  << ", above EFG/Solver tolerance = "
                  << parameters.solver_tolerance << " (" << rhs.size()
                  << " unknowns; EFG/Direct solver limit = "
                  << parameters.direct_solver_limit
                  << " selects the direct solver up to that size)";
          // Spheres on flat cells hold hundreds of particles: ML coarsens
          // the wide stencils poorly (doc/theory.md section 2.3).
          if (parameters.support_shape ==
              EFG::EFGParameters::SupportShape::sphere)
            message << "; a support is expected to hold "
                    << static_cast<unsigned int>(
                         particle_set.expected_particles_per_support())
                    << " particles: EFG/Support shape = ellipsoid holds "
                    << "about 34 on any cells";
          throw std::runtime_error(message.str());
        }
    }



    EFGStaticReport
    EFGStaticSolver::solve()
    {
      const MPI_Comm  comm = particle_set.get_communicator();
      EFGStaticReport report;

      search = std::make_unique<EFG::NeighbourSearch<dim>>(
        particle_set, parameters.fallback_support_factor);
      const EFG::Visibility<dim> *visible =
        parameters.visibility ? &obstacles : nullptr;
      cells.reinit_cells(tria, parameters.quadrature_order);
      cells.compute(*search, visible, parameters.conditioning_threshold);
      faces.reinit_boundary_faces(tria, parameters.face_order());
      faces.compute(*search, visible, parameters.conditioning_threshold);

      constraints.clear();
      constraints.reinit(particle_set.locally_relevant_dofs());
      const auto modes = free_rigid_modes();
      constraints.close();
      report.n_free_rigid_modes = modes.size();

      TrilinosWrappers::MPI::Vector rhs(particle_set.locally_owned_dofs(),
                                        comm);
      assemble(rhs);
      report.n_unseen_particles = decouple_unseen_particles();

      // Equilibrate the load, then honour the fixed components.
      const double load      = rhs.l2_norm();
      double       imbalance = 0;
      for (const auto &mode : modes)
        {
          const double component = rhs * mode;
          imbalance += component * component;
          rhs.add(-component, mode);
        }
      report.load_imbalance = load > 0 ? std::sqrt(imbalance) / load : 0.;
      for (const auto &line : constraints.get_lines())
        if (rhs.locally_owned_elements().is_element(line.index))
          rhs[line.index] = 0;
      rhs.compress(VectorOperation::insert);

      TrilinosWrappers::MPI::Vector solution(particle_set.locally_owned_dofs(),
                                             comm);
      solve_linear_system(rhs, solution, report);
      constraints.distribute(solution);
      for (const auto &mode : modes)
        solution.add(-(solution * mode), mode);

      ghosted_solution.reinit(particle_set.locally_owned_dofs(),
                              particle_set.locally_relevant_dofs(),
                              comm);
      ghosted_solution = solution;

      report.n_particles     = particle_set.n_global();
      report.material_volume = Utilities::MPI::sum(
        std::accumulate(cells.JxW.begin(), cells.JxW.end(), 0.), comm);
      report.n_quadrature_points =
        Utilities::MPI::sum<unsigned long long>(cells.n_points(), comm);
      report.average_support =
        Utilities::MPI::sum<double>(cells.n_entries(), comm) /
        report.n_quadrature_points;
      report.bytes_per_quadrature_point =
        Utilities::MPI::sum(cells.bytes_per_point() * cells.n_points(), comm) /
        report.n_quadrature_points;
      return report;
    }



    void
    EFGStaticSolver::interpolate(const EFG::EFGValues<dim> &values,
                                 const unsigned int         q,
                                 Tensor<1, dim>            &u,
                                 Tensor<2, dim>            &grad_u) const
    {
      const auto indices = values.particle_indices();
      const auto s       = values.support(q);
      u                  = Tensor<1, dim>();
      grad_u             = Tensor<2, dim>();
      for (unsigned int k = 0; k < s.n; ++k)
        for (unsigned int d = 0; d < dim; ++d)
          {
            const double coefficient =
              ghosted_solution[particle_set.dof(indices[s.local[k]], d)];
            u[d] += s.values[k] * coefficient;
            grad_u[d] += coefficient * s.gradients[k];
          }
    }



    void
    EFGStaticSolver::evaluate_local(
      const std::vector<Point<dim>> &points,
      std::vector<Tensor<1, dim>>   &values,
      std::vector<Tensor<2, dim>>   &gradients) const
    {
      EFG::ShapeTable<dim> table;
      table.reinit_points(points);
      table.compute(*search,
                    parameters.visibility ? &obstacles : nullptr,
                    parameters.conditioning_threshold);
      EFG::EFGValues<dim> point_values(table);
      values.resize(points.size());
      gradients.resize(points.size());
      for (unsigned int p = 0; p < points.size(); ++p)
        {
          point_values.reinit_group(p);
          interpolate(point_values, 0, values[p], gradients[p]);
        }
    }



    void
    EFGStaticSolver::evaluate(const std::vector<Point<dim>> &points,
                              std::vector<Tensor<1, dim>>   &values,
                              std::vector<Tensor<2, dim>>   &gradients) const
    {
      const MPI_Comm       comm    = particle_set.get_communicator();
      const unsigned int   my_rank = Utilities::MPI::this_mpi_process(comm);
      const MappingQ1<dim> mapping;
      std::vector<unsigned int> owner(points.size(),
                                      numbers::invalid_unsigned_int);
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          for (unsigned int p = 0; p < points.size(); ++p)
            if (owner[p] != my_rank &&
                cell->bounding_box().point_inside(points[p], 1e-12))
              {
                try
                  {
                    const Point<dim> unit =
                      mapping.transform_real_to_unit_cell(cell, points[p]);
                    if (GeometryInfo<dim>::is_inside_unit_cell(unit, 1e-10))
                      owner[p] = my_rank;
                  }
                catch (const typename Mapping<dim>::ExcTransformationFailed &)
                  {
                  }
              }
      MPI_Allreduce(
        MPI_IN_PLACE, owner.data(), owner.size(), MPI_UNSIGNED, MPI_MIN, comm);
      for (unsigned int p = 0; p < points.size(); ++p)
        if (owner[p] == numbers::invalid_unsigned_int)
          {
            std::ostringstream message;
            message << "the evaluation point (" << points[p]
                    << ") of the static EFG solution lies in no cell of the "
                       "mesh";
            throw std::runtime_error(message.str());
          }
      std::vector<Point<dim>> mine;
      for (unsigned int p = 0; p < points.size(); ++p)
        if (owner[p] == my_rank)
          mine.push_back(points[p]);
      std::vector<Tensor<1, dim>> my_values;
      std::vector<Tensor<2, dim>> my_gradients;
      evaluate_local(mine, my_values, my_gradients);

      std::vector<double> flat(points.size() * (dim + dim * dim), 0.);
      for (unsigned int p = 0, m = 0; p < points.size(); ++p)
        if (owner[p] == my_rank)
          {
            my_values[m].unroll(flat.begin() + p * (dim + dim * dim),
                                flat.begin() + p * (dim + dim * dim) + dim);
            my_gradients[m].unroll(flat.begin() + p * (dim + dim * dim) + dim,
                                   flat.begin() + (p + 1) * (dim + dim * dim));
            ++m;
          }
      Utilities::MPI::sum(flat, comm, flat);
      values.resize(points.size());
      gradients.resize(points.size());
      for (unsigned int p = 0; p < points.size(); ++p)
        {
          for (unsigned int d = 0; d < dim; ++d)
            values[p][d] = flat[p * (dim + dim * dim) + d];
          for (unsigned int d = 0; d < dim * dim; ++d)
            gradients[p][d / dim][d % dim] =
              flat[p * (dim + dim * dim) + dim + d];
        }
    }



    ErrorNorms
    EFGStaticSolver::compute_errors(const VectorFunction   &u,
                                    const GradientFunction &grad_u,
                                    const unsigned int      order) const
    {
      EFG::ShapeTable<dim> table;
      table.reinit_cells(tria, order);
      table.compute(*search,
                    parameters.visibility ? &obstacles : nullptr,
                    parameters.conditioning_threshold);
      EFG::EFGValues<dim> values(table);
      double              l2 = 0, energy = 0;
      for (unsigned int g = 0; g < table.n_groups(); ++g)
        {
          values.reinit_group(g);
          for (unsigned int q = 0; q < values.n_quadrature_points(); ++q)
            {
              const Point<dim> &x = values.quadrature_point(q);
              Tensor<1, dim>    uh;
              Tensor<2, dim>    grad_uh;
              interpolate(values, q, uh, grad_uh);
              const Tensor<2, dim> grad_error = grad_uh - grad_u(x);
              l2 += (uh - u(x)).norm_square() * values.JxW(q);
              energy +=
                stress(grad_error) * symmetrize(grad_error) * values.JxW(q);
            }
        }
      const MPI_Comm comm = particle_set.get_communicator();
      return {std::sqrt(Utilities::MPI::sum(l2, comm)),
              std::sqrt(Utilities::MPI::sum(energy, comm))};
    }
  } // namespace EFGSolid
} // namespace meshfrac
