#include <algorithm>
#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/lac/lapack_full_matrix.h>
#include <limits>
#include <meshfrac/material/material_point_state.h>
#include <meshfrac/shell/shell_dofs.h>
#include <meshfrac/shell/shell_elasticity.h>
#include <meshfrac/shell/shell_explicit_system.h>

namespace meshfrac
{
  namespace Shell
  {
    using namespace dealii;
    using Shell::ShellElement;
    using TimeIntegration::DistributedVector;

    namespace
    {
      /// The MITC4 tying points: (0, -1), (0, 1) of E_rt and (-1, 0),
      /// (1, 0) of E_st.
      const std::array<Point<2>, 4> tying_points = {
        {Point<2>(0, -1), Point<2>(0, 1), Point<2>(-1, 0), Point<2>(1, 0)}};

      /// The in-plane index i of the strain E_it tied at tying point @p p.
      unsigned int
      tied_component(const unsigned int p)
      {
        return p < 2 ? 0 : 1;
      }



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
      const Material::MaterialParameters        &material_parameters,
      const Shell::ShellModel::DirectorFunction &director,
      const PressureFunction                    &pressure,
      const double                               minimum_stable_step)
      : triangulation(triangulation)
      , shell_model(triangulation, section, director)
      , material(material_parameters, section.shear_correction)
      , pressure(pressure)
      , fe(FE_Q<2, 3>(1), ShellElement::dofs_per_node)
      , dof_handler(triangulation)
    {
      dof_handler.distribute_dofs(fe);
      initialize_vector(mass);
      initialize_vector(ghosted_u);

      const SymmetricTensor<4, 3> C =
        Shell::plane_stress_elasticity(section.youngs_modulus,
                                       section.poissons_ratio,
                                       section.shear_correction);
      const auto        order          = Shell::element_dof_order(fe);
      double            largest_omega2 = 0;
      const auto        n_points       = section.n_thickness_points;
      const QGauss<2>   in_plane(2);
      const QGauss<1>   through(n_points);
      const double      density = material.density();
      double            added_mass = 0;
      std::vector<bool> has_node(triangulation.n_vertices(), false);
      frames.resize(triangulation.n_vertices());
      cell_index.assign(triangulation.n_active_cells(),
                        numbers::invalid_unsigned_int);
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const ShellElement element = shell_model.element(cell);
            CellData           data;
            data.cell      = cell;
            data.dofs      = Shell::element_dofs(dof_handler, cell, order);
            data.thickness = section.thickness(cell->material_id());
            data.volume    = Shell::element_volume(element, n_points);
            Vector<double> m =
              Shell::element_lumped_mass(element, density, n_points);
            double omega2 = largest_eigenvalue(
              Shell::element_stiffness(element, C, n_points), m);
            // Selective mass scaling: omega_e^2 goes as 1 / m, so the
            // factor (minimum omega_e / 2)^2 brings 2 / omega_e to the
            // minimum.
            if (const double factor =
                  minimum_stable_step * minimum_stable_step * omega2 / 4;
                factor > 1)
              {
                m *= factor;
                omega2 /= factor;
                added_mass += (factor - 1) * density * data.volume;
                ++n_scaled_cells;
              }
            for (unsigned int k = 0; k < ShellElement::n_dofs; ++k)
              mass[data.dofs[k]] += m[k];
            largest_omega2 = std::max(largest_omega2, omega2);

            for (unsigned int j = 0; j < through.size(); ++j)
              {
                const double t = 2 * through.point(j)[0] - 1;
                TyingData    tying;
                tying.t = t;
                for (unsigned int p = 0; p < tying_points.size(); ++p)
                  {
                    const Tensor<2, 3> J = element.jacobian(tying_points[p][0],
                                                            tying_points[p][1],
                                                            t);
                    tying.metric[p] = (transpose(J) * J)[tied_component(p)][2];
                  }
                data.tying.push_back(tying);
                for (unsigned int i = 0; i < in_plane.size(); ++i)
                  {
                    PointData point;
                    point.r = 2 * in_plane.point(i)[0] - 1;
                    point.s = 2 * in_plane.point(i)[1] - 1;
                    point.t = t;
                    const Tensor<2, 3> J =
                      element.jacobian(point.r, point.s, t);
                    point.weight = std::abs(determinant(J)) * 8 *
                                   in_plane.weight(i) * through.weight(j);
                    point.to_local =
                      element.covariant_to_local(point.r, point.s, t);
                    point.metric = symmetrize(transpose(J) * J);
                    point.state  = material.initial_state();
                    data.points.push_back(point);
                  }
              }
            for (const auto &point : Shell::surface_points(element))
              data.load_points.push_back(point.position);
            data.orientation =
              element.surface_normal(0, 0) * element.director(0, 0) < 0 ? -1 :
                                                                          1;

            for (unsigned int v = 0; v < ShellElement::n_nodes; ++v)
              {
                const unsigned int vertex = cell->vertex_index(v);
                if (!has_node[vertex])
                  {
                    has_node[vertex]     = true;
                    frames[vertex]       = shell_model.frame(vertex);
                    const unsigned int k = v * ShellElement::dofs_per_node;
                    nodes.push_back({vertex,
                                     {{data.dofs[k + 3], data.dofs[k + 4]}},
                                     {{0, 0}}});
                  }
              }
            cell_index[cell->active_cell_index()] = cells.size();
            cells.push_back(std::move(data));
          }
      mass.compress(VectorOperation::add);
      const MPI_Comm comm = mass.get_mpi_communicator();
      critical_time_step =
        2 / std::sqrt(Utilities::MPI::max(largest_omega2, comm));
      mass_added_fraction = Utilities::MPI::sum(added_mass, comm) /
                            (density * material_volume());
      n_scaled_cells = Utilities::MPI::sum(n_scaled_cells, comm);
    }



    void
    ShellExplicitSystem::fix_component(const Predicate   &where,
                                       const unsigned int component)
    {
      AssertIndexRange(component, ShellElement::dofs_per_node);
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
    ShellExplicitSystem::set_initial_velocity(const VelocityFunction &velocity)
    {
      velocity_function = velocity;
    }



    void
    ShellExplicitSystem::initial_velocity(DistributedVector &velocity) const
    {
      if (!velocity_function)
        return;
      for (const CellData &data : cells)
        for (unsigned int v = 0; v < ShellElement::n_nodes; ++v)
          {
            const Tensor<1, 3> value = velocity_function(data.cell->vertex(v));
            for (unsigned int c = 0; c < 3; ++c)
              {
                const auto dof = data.dofs[v * ShellElement::dofs_per_node + c];
                if (velocity.locally_owned_elements().is_element(dof))
                  velocity[dof] = value[c];
              }
          }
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



    ShellElement
    ShellExplicitSystem::current_element(const CellData &data) const
    {
      std::array<Point<3>, ShellElement::n_nodes>             positions;
      std::array<Shell::DirectorFrame, ShellElement::n_nodes> current;
      for (unsigned int v = 0; v < ShellElement::n_nodes; ++v)
        {
          positions[v] = data.cell->vertex(v);
          for (unsigned int c = 0; c < 3; ++c)
            positions[v][c] +=
              ghosted_u[data.dofs[v * ShellElement::dofs_per_node + c]];
          current[v] = frames[data.cell->vertex_index(v)];
        }
      const double h = data.thickness;
      return ShellElement(positions, current, {{h, h, h, h}});
    }



    Tensor<2, 3>
    ShellExplicitSystem::deformation_gradient(const CellIterator &cell,
                                              const double        r,
                                              const double        s,
                                              const double        t) const
    {
      return current_element(data(cell)).jacobian(r, s, t) *
             invert(shell_model.element(cell).jacobian(r, s, t));
    }



    void
    ShellExplicitSystem::update_frames()
    {
      for (Node &node : nodes)
        {
          Shell::DirectorFrame &frame = frames[node.vertex];
          const double          alpha = ghosted_u[node.dofs[0]],
                       beta           = ghosted_u[node.dofs[1]];
          frame                       = Shell::rotated(frame,
                                 (alpha - node.rotation[0]) * frame.v1 +
                                   (beta - node.rotation[1]) * frame.v2);
          node.rotation               = {{alpha, beta}};
        }
    }



    double
    ShellExplicitSystem::add_internal_force(
      CellData                     &data,
      const ShellElement           &current,
      const double                  time_step,
      ShellElement::PerDof<double> &forces) const
    {
      double             work     = 0;
      const unsigned int n_levels = data.tying.size();
      for (unsigned int j = 0; j < n_levels; ++j)
        {
          const TyingData &tying = data.tying[j];
          const double     t     = tying.t;
          // The current base vectors and strains at the tying points.
          std::array<Tensor<2, 3>, 4> J_tying;
          std::array<double, 4>       E_tying, weight = {{0, 0, 0, 0}};
          for (unsigned int p = 0; p < tying_points.size(); ++p)
            {
              J_tying[p] =
                current.jacobian(tying_points[p][0], tying_points[p][1], t);
              const unsigned int i    = tied_component(p);
              double             g_it = 0;
              for (unsigned int m = 0; m < 3; ++m)
                g_it += J_tying[p][m][i] * J_tying[p][m][2];
              E_tying[p] = 0.5 * (g_it - tying.metric[p]);
            }

          for (unsigned int q = 4 * j; q < 4 * j + 4; ++q)
            {
              PointData            &point = data.points[q];
              const double          r = point.r, s = point.s;
              const Tensor<2, 3>    J = current.jacobian(r, s, t);
              SymmetricTensor<2, 3> E =
                0.5 * (symmetrize(transpose(J) * J) - point.metric);
              const double a_r = 0.5 * (1 - s), b_r = 0.5 * (1 + s),
                           a_s = 0.5 * (1 - r), b_s = 0.5 * (1 + r);
              E[0][2] = a_r * E_tying[0] + b_r * E_tying[1];
              E[1][2] = a_s * E_tying[2] + b_s * E_tying[3];

              double                      density = 0;
              const SymmetricTensor<2, 3> S_local =
                material.update(time_step,
                                ShellElement::to_local(point.to_local, E),
                                point.state,
                                density);
              work += density * point.weight;
              // Contravariant components S^ij = T^T S_local T.
              SymmetricTensor<2, 3> S =
                symmetrize(transpose(point.to_local) * Tensor<2, 3>(S_local) *
                           point.to_local);
              S *= point.weight;
              // 2 S^rt dE_rt and 2 S^st dE_st go to the tying points.
              weight[0] += 2 * a_r * S[0][2];
              weight[1] += 2 * b_r * S[0][2];
              weight[2] += 2 * a_s * S[1][2];
              weight[3] += 2 * b_s * S[1][2];
              S[0][2] = S[1][2] = 0;
              current.add_virtual_work(r, s, t, J * Tensor<2, 3>(S), forces);
            }

          // dE_it = (g_i . dg_t + g_t . dg_i) / 2 at the tying points.
          for (unsigned int p = 0; p < tying_points.size(); ++p)
            {
              const unsigned int i = tied_component(p);
              Tensor<2, 3>       P;
              for (unsigned int m = 0; m < 3; ++m)
                {
                  P[m][i] = 0.5 * weight[p] * J_tying[p][m][2];
                  P[m][2] = 0.5 * weight[p] * J_tying[p][m][i];
                }
              current.add_virtual_work(
                tying_points[p][0], tying_points[p][1], t, P, forces);
            }
        }
      return work;
    }



    void
    ShellExplicitSystem::compute_forces(const double             time,
                                        const double             time_step,
                                        const DistributedVector &displacement,
                                        const DistributedVector &velocity,
                                        DistributedVector       &internal_force,
                                        DistributedVector       &external_force,
                                        double &total_plastic_work)
    {
      (void)velocity;
      ghosted_u.copy_locally_owned_data_from(displacement);
      ghosted_u.update_ghost_values();
      update_frames();
      internal_force = 0;
      external_force = 0;
      const QGauss<2> mid_surface(2);
      for (CellData &data : cells)
        if (!data.eroded)
          {
            const ShellElement           current = current_element(data);
            ShellElement::PerDof<double> f       = {};
            plastic_work += add_internal_force(data, current, time_step, f);
            for (unsigned int k = 0; k < ShellElement::n_dofs; ++k)
              internal_force[data.dofs[k]] += f[k];

            // The follower pressure on the current mid-surface.
            for (unsigned int q = 0; q < mid_surface.size(); ++q)
              {
                const double r = 2 * mid_surface.point(q)[0] - 1,
                             s = 2 * mid_surface.point(q)[1] - 1;
                // 4: the area of [-1, 1]^2 over that of the unit square.
                const Tensor<1, 3> force =
                  (data.orientation * 4 * mid_surface.weight(q) *
                   pressure(data.load_points[q], time)) *
                  current.surface_normal(r, s);
                const auto N = ShellElement::shape_values(r, s);
                for (unsigned int a = 0; a < ShellElement::n_nodes; ++a)
                  for (unsigned int c = 0; c < 3; ++c)
                    external_force[data.dofs[a * ShellElement::dofs_per_node +
                                             c]] += N[a] * force[c];
              }
          }
      internal_force.compress(VectorOperation::add);
      external_force.compress(VectorOperation::add);
      total_plastic_work =
        Utilities::MPI::sum(plastic_work, triangulation.get_communicator());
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
      const double c =
        std::sqrt(section.youngs_modulus /
                  (material.density() *
                   (1 - section.poissons_ratio * section.poissons_ratio)));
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
      unsigned int n_eroded = 0;
      for (CellData &data : cells)
        if (!data.eroded)
          for (const PointData &point : data.points)
            if (const SymmetricTensor<2, 3> sigma =
                  Shell::FibreMaterial::cauchy_stress(point.state);
                // The norm bounds the largest principal stress: most
                // points need no eigenvalues.
                sigma.norm() >= critical_stress &&
                eigenvalues(sigma)[0] >= critical_stress)
              {
                data.eroded = true;
                eroded_energy += stored_energy(data);
                ++n_eroded;
                break;
              }
      return n_eroded;
    }



    double
    ShellExplicitSystem::stored_energy(const CellData &data) const
    {
      double energy = 0;
      for (const PointData &point : data.points)
        energy += material.stored_energy_density(point.state) * point.weight;
      return energy;
    }



    TimeIntegration::StateEnergy
    ShellExplicitSystem::state_energy() const
    {
      TimeIntegration::StateEnergy local{0, eroded_energy};
      for (const CellData &data : cells)
        if (!data.eroded)
          local.stored += stored_energy(data);
      return TimeIntegration::sum(local, triangulation.get_communicator());
    }



    Shell::CellFields
    ShellExplicitSystem::cell_fields() const
    {
      const unsigned int n = triangulation.n_active_cells();
      Shell::CellFields  fields;
      for (Vector<double> *field : {&fields.effective_stress,
                                    &fields.max_principal_stress,
                                    &fields.equivalent_plastic_strain,
                                    &fields.temperature,
                                    &fields.damage})
        field->reinit(n);
      for (const CellData &data : cells)
        {
          const unsigned int c         = data.cell->active_cell_index();
          double            &von_mises = fields.effective_stress[c],
                 &principal            = fields.max_principal_stress[c],
                 &plastic_strain       = fields.equivalent_plastic_strain[c],
                 &temperature          = fields.temperature[c];
          von_mises = principal = -std::numeric_limits<double>::max();
          for (const PointData &point : data.points)
            {
              const SymmetricTensor<2, 3> sigma =
                Shell::FibreMaterial::cauchy_stress(point.state);
              von_mises =
                std::max(von_mises, Material::von_mises_stress(sigma));
              principal = std::max(principal, eigenvalues(sigma)[0]);
              plastic_strain =
                std::max(plastic_strain,
                         point.state.material.equivalent_plastic_strain);
              temperature =
                std::max(temperature, point.state.material.temperature);
            }
          fields.damage[c] = data.eroded ? 1 : 0;
        }
      return fields;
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
  } // namespace Shell
} // namespace meshfrac
