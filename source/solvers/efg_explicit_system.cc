#include <algorithm>
#include <deal.II/base/mpi.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/lac/vector_operation.h>
#include <meshfrac/geometry/boundary_ids.h>
#include <meshfrac/solvers/efg_explicit_system.h>

namespace meshfrac
{
  namespace Solvers
  {
    using namespace dealii;

    namespace
    {
      /// Call @p f(local particle, N, Grad N, point index) for the entries of
      /// group @p g of @p table.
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
    } // namespace



    EFGExplicitSystem::EFGExplicitSystem(
      const parallel::distributed::Triangulation<3> &tria,
      const EFG::EFGParameters                      &parameters,
      const EFG::Visibility<3>                      *visibility,
      std::unique_ptr<Material::MaterialModel>       material_model,
      std::unique_ptr<Loading::PressureHistory>      pressure_history,
      const bool                                     fixed_ends,
      const double                                   tube_length)
      : tria(tria)
      , material(std::move(material_model))
      , pressure(std::move(pressure_history))
    {
      const MPI_Comm comm = tria.get_communicator();
      particle_set.build(tria, parameters);
      search = std::make_unique<EFG::NeighbourSearch<3>>(
        particle_set, parameters.fallback_support_factor);
      if (parameters.integration == "particles")
        {
          // Nodal integration: the owned particles with their volumes.
          std::vector<Point<3>> positions;
          std::vector<double>   volumes;
          for (unsigned int i = 0; i < particle_set.n_locally_owned(); ++i)
            {
              positions.push_back(particle_set.position(i));
              volumes.push_back(particle_set.volume(i));
            }
          cells.reinit_points(positions, volumes);
          const double c_d = material->dilatational_wave_speed(
            material->initial_state().temperature);
          stabilisation =
            parameters.stabilisation_factor * material->density() * c_d * c_d;
        }
      else
        cells.reinit_cells(tria, parameters.quadrature_order);
      cells.compute(*search, visibility, parameters.conditioning_threshold);
      faces.reinit_boundary_faces(tria, parameters.quadrature_order);
      faces.compute(*search, visibility, parameters.conditioning_threshold);

      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                cell->face(f)->boundary_id() ==
                  Geometry::BoundaryIds::inner_surface)
              {
                const unsigned int g = faces.group(
                  GeometryInfo<3>::faces_per_cell * cell->active_cell_index() +
                  f);
                if (g != numbers::invalid_unsigned_int)
                  pressure_groups.push_back(g);
              }
      for (const unsigned int g : pressure_groups)
        for (unsigned int q = faces.group_point_start[g];
             q < faces.group_point_start[g + 1];
             ++q)
          face_x.push_back(faces.points[q][0]);
      face_p.resize(face_x.size());
      F_face.resize(face_x.size());

      partitioner = std::make_shared<Utilities::MPI::Partitioner>(
        particle_set.locally_owned_dofs(),
        particle_set.locally_relevant_dofs(),
        comm);
      vector_index.resize(particle_set.n_local());
      for (unsigned int i = 0; i < particle_set.n_local(); ++i)
        vector_index[i] = partitioner->global_to_local(particle_set.dof(i, 0));

      // Row-sum lumped mass; a non-positive row sum (possible in principle
      // for MLS functions) falls back to rho0 V_I.
      initialize_vector(mass);
      const double rho = material->density();
      for (unsigned int g = 0; g < cells.n_groups(); ++g)
        for_each_entry(cells,
                       g,
                       [&](const unsigned int i,
                           const double       N,
                           const Tensor<1, 3> &,
                           const unsigned int q) {
                         for (unsigned int c = 0; c < 3; ++c)
                           mass.local_element(vector_index[i] + c) +=
                             rho * N * cells.JxW[q];
                       });
      mass.compress(VectorOperation::add);
      for (unsigned int i = 0; i < particle_set.n_locally_owned(); ++i)
        if (!(mass.local_element(vector_index[i]) > 0))
          for (unsigned int c = 0; c < 3; ++c)
            mass.local_element(vector_index[i] + c) =
              rho * particle_set.volume(i);

      if (fixed_ends)
        for (unsigned int i = 0; i < particle_set.n_locally_owned(); ++i)
          {
            const double x = particle_set.position(i)[0];
            const double r = particle_set.support_radius(i);
            if (x < r || tube_length - x < r)
              constrained.push_back(i);
          }

      min_spacing = std::numeric_limits<double>::max();
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          min_spacing = std::min(min_spacing, cell->minimum_vertex_distance());
      min_spacing = Utilities::MPI::min(min_spacing, comm);

      if (stabilisation > 0)
        initialize_stabilisation();

      const unsigned int n_points = cells.n_points();
      F_old.assign(n_points, unit_symmetric_tensor<3>());
      F_new = F_old;
      P.resize(n_points);
      states.assign(n_points, material->initial_state());
      plastic_increment.resize(n_points);
      active.assign(n_points, true);
      initial_rcond = cells.rcond;
      internal_force_timer.reset();
      material_timer.reset();
    }



    void
    EFGExplicitSystem::initialize_stabilisation()
    {
      // Per entry dX_J = X_J - X, per point the constant sums and
      // c = 2 alpha M V / sum_J |dX_J|^2, per particle the diagonal
      // sum over the points of its support of c.
      entry_offset.resize(cells.n_entries());
      fit.assign(cells.n_points(), LinearFit());
      initialize_vector(stabilisation_diagonal);
      std::vector<unsigned int> entry_particle(cells.n_entries());
      for (unsigned int g = 0; g < cells.n_groups(); ++g)
        for (unsigned int e = cells.entry_start[cells.group_point_start[g]];
             e < cells.entry_start[cells.group_point_start[g + 1]];
             ++e)
          entry_particle[e] =
            cells.group_particles[cells.group_particle_start[g] +
                                  cells.entry_local[e]];
      for (unsigned int q = 0; q < cells.n_points(); ++q)
        {
          for (unsigned int e = cells.entry_start[q];
               e < cells.entry_start[q + 1];
               ++e)
            {
              entry_offset[e] =
                particle_set.position(entry_particle[e]) - cells.points[q];
              fit[q].s1 += entry_offset[e];
              fit[q].s2 += outer_product(entry_offset[e], entry_offset[e]);
            }
          const double m     = trace(fit[q].s2);
          fit[q].coefficient = m > 0 ? 2 * stabilisation * cells.JxW[q] / m : 0;
          for (unsigned int e = cells.entry_start[q];
               e < cells.entry_start[q + 1];
               ++e)
            for (unsigned int c = 0; c < 3; ++c)
              stabilisation_diagonal.local_element(
                vector_index[entry_particle[e]] + c) += fit[q].coefficient;
        }
      stabilisation_diagonal.compress(VectorOperation::add);
    }



    void
    EFGExplicitSystem::initialize_vector(DistributedVector &vector) const
    {
      vector.reinit(partitioner);
    }



    void
    EFGExplicitSystem::deformation_gradients(
      const EFG::ShapeTable<3>  &table,
      const DistributedVector   &u,
      std::vector<Tensor<2, 3>> &result) const
    {
      // All groups of the cell table, or the pressure groups of the face
      // table (result then in the order of pressure_groups).
      const bool         all = (&table == &cells);
      const unsigned int n_groups =
        all ? table.n_groups() : pressure_groups.size();
      unsigned int out = 0;
      for (unsigned int k = 0; k < n_groups; ++k)
        {
          const unsigned int  g     = all ? k : pressure_groups[k];
          const unsigned int  first = table.group_particle_start[g];
          const unsigned int  n     = table.group_particle_start[g + 1] - first;
          const unsigned int *particles = table.group_particles.data() + first;
          if (buffer.size() < n)
            buffer.resize(n);
          for (unsigned int j = 0; j < n; ++j)
            {
              const unsigned int base = vector_index[particles[j]];
              for (unsigned int c = 0; c < 3; ++c)
                buffer[j][c] = u.local_element(base + c);
            }
          for (unsigned int q = table.group_point_start[g];
               q < table.group_point_start[g + 1];
               ++q, ++out)
            {
              Tensor<2, 3> F = unit_symmetric_tensor<3>();
              for (unsigned int e = table.entry_start[q];
                   e < table.entry_start[q + 1];
                   ++e)
                {
                  const Tensor<1, 3> &uI = buffer[table.entry_local[e]];
                  const Tensor<1, 3> &dN = table.gradients[e];
                  for (unsigned int a = 0; a < 3; ++a)
                    for (unsigned int b = 0; b < 3; ++b)
                      F[a][b] += uI[a] * dN[b];
                }
              result[out] = F;
              if (all && stabilisation > 0)
                add_stabilisation_sums(q, F);
            }
        }
    }



    void
    EFGExplicitSystem::add_stabilisation_sums(const unsigned int  q,
                                              const Tensor<2, 3> &F) const
    {
      // z_J = u_J - u_h - G dX_J (G = F - I) summed: Z = U - n u_h - G s1,
      // S = sum_J z_J (x) dX_J = B - u_h (x) s1 - G s2, with U = sum_J u_J,
      // B = sum_J u_J (x) dX_J and the constant sums s1 = sum_J dX_J,
      // s2 = sum_J dX_J (x) dX_J. The force on particle K is then
      // c (u_K - u_h - G dX_K - N_K Z - S Grad N_K): the first term is the
      // diagonal c u_K (stabilisation_diagonal), the others go with the
      // scatter of P Grad N.
      Tensor<1, 3> u_h, U;
      Tensor<2, 3> B;
      for (unsigned int e = cells.entry_start[q]; e < cells.entry_start[q + 1];
           ++e)
        {
          const Tensor<1, 3> &uJ = buffer[cells.entry_local[e]];
          u_h += cells.values[e] * uJ;
          U += uJ;
          B += outer_product(uJ, entry_offset[e]);
        }
      const Tensor<2, 3> G = F - unit_symmetric_tensor<3>();
      LinearFit         &f = fit[q];
      f.u_h                = u_h;
      f.Z = U - double(cells.entry_start[q + 1] - cells.entry_start[q]) * u_h -
            G * f.s1;
      f.S = B - outer_product(u_h, f.s1) - G * f.s2;
    }



    void
    EFGExplicitSystem::compute_forces(const double             time,
                                      const double             time_step,
                                      const DistributedVector &displacement,
                                      const DistributedVector &,
                                      DistributedVector &internal_force,
                                      DistributedVector &external_force,
                                      double            &plastic_work)
    {
      // A ghosted copy: the integrator's vectors stay unghosted.
      if (u_ghosted.size() == 0)
        initialize_vector(u_ghosted);
      u_ghosted.copy_locally_owned_data_from(displacement);
      u_ghosted.update_ghost_values();

      // Internal force: F, one batched material update, scatter P Grad N.
      internal_force_timer.start();
      deformation_gradients(cells, u_ghosted, F_new);
      internal_force_timer.stop();
      material_timer.start();
      material->update(time_step,
                       make_array_view(std::as_const(F_old)),
                       make_array_view(std::as_const(F_new)),
                       make_array_view(states),
                       make_array_view(P),
                       make_array_view(plastic_increment));
      material_timer.stop();
      internal_force_timer.start();
      for (unsigned int q = 0; q < cells.n_points(); ++q)
        if (active[q])
          plastic_work_local += plastic_increment[q] * cells.JxW[q];
        else
          {
            states[q].kirchhoff_stress = 0;
            P[q]                       = 0;
          }
      F_old.swap(F_new);

      // Scatter per group into the gather buffer (contiguous), then once
      // into the vector.
      internal_force = 0;
      for (unsigned int g = 0; g < cells.n_groups(); ++g)
        {
          clear_buffer(cells, g);
          for (unsigned int q = cells.group_point_start[g];
               q < cells.group_point_start[g + 1];
               ++q)
            {
              // F_old now holds F_{n+1}; P belongs to it.
              Tensor<2, 3> PJ = P[q] * cells.JxW[q];
              if (stabilisation > 0)
                {
                  // The stabilisation force without its diagonal part
                  // (add_stabilisation_sums()).
                  const double       c = fit[q].coefficient;
                  const Tensor<2, 3> cG =
                    c * (F_old[q] - unit_symmetric_tensor<3>());
                  const Tensor<1, 3> cZ  = c * fit[q].Z;
                  const Tensor<1, 3> cuh = c * fit[q].u_h;
                  PJ -= c * fit[q].S;
                  for (unsigned int e = cells.entry_start[q];
                       e < cells.entry_start[q + 1];
                       ++e)
                    buffer[cells.entry_local[e]] += PJ * cells.gradients[e] -
                                                    cG * entry_offset[e] -
                                                    cells.values[e] * cZ - cuh;
                }
              else
                for (unsigned int e = cells.entry_start[q];
                     e < cells.entry_start[q + 1];
                     ++e)
                  buffer[cells.entry_local[e]] += PJ * cells.gradients[e];
            }
          add_buffer(cells, g, internal_force);
        }
      internal_force.compress(VectorOperation::add);
      if (stabilisation > 0)
        for (unsigned int i = 0; i < particle_set.n_locally_owned(); ++i)
          for (unsigned int c = 0; c < 3; ++c)
            internal_force.local_element(vector_index[i] + c) +=
              stabilisation_diagonal.local_element(vector_index[i] + c) *
              u_ghosted.local_element(vector_index[i] + c);
      internal_force_timer.stop();

      // Follower pressure on the inner surface (Nanson):
      // t dA = -p J F^-T N dA0, once per point, then N_I t dA per entry.
      external_force = 0;
      deformation_gradients(faces, u_ghosted, F_face);
      pressure->pressures(make_array_view(std::as_const(face_x)),
                          time,
                          make_array_view(face_p));
      unsigned int k = 0;
      for (const unsigned int g : pressure_groups)
        {
          clear_buffer(faces, g);
          for (unsigned int q = faces.group_point_start[g];
               q < faces.group_point_start[g + 1];
               ++q, ++k)
            {
              const Tensor<2, 3> &F = F_face[k];
              const Tensor<1, 3>  t = -face_p[k] * determinant(F) *
                                     faces.JxW[q] *
                                     (transpose(invert(F)) * faces.normals[q]);
              for (unsigned int e = faces.entry_start[q];
                   e < faces.entry_start[q + 1];
                   ++e)
                buffer[faces.entry_local[e]] += faces.values[e] * t;
            }
          add_buffer(faces, g, external_force);
        }
      external_force.compress(VectorOperation::add);

      plastic_work =
        Utilities::MPI::sum(plastic_work_local, tria.get_communicator());
    }



    void
    EFGExplicitSystem::clear_buffer(const EFG::ShapeTable<3> &table,
                                    const unsigned int        g) const
    {
      const unsigned int n =
        table.group_particle_start[g + 1] - table.group_particle_start[g];
      if (buffer.size() < n)
        buffer.resize(n);
      std::fill(buffer.begin(), buffer.begin() + n, Tensor<1, 3>());
    }



    void
    EFGExplicitSystem::add_buffer(const EFG::ShapeTable<3> &table,
                                  const unsigned int        g,
                                  DistributedVector        &vector) const
    {
      const unsigned int  first     = table.group_particle_start[g];
      const unsigned int  n         = table.group_particle_start[g + 1] - first;
      const unsigned int *particles = table.group_particles.data() + first;
      for (unsigned int j = 0; j < n; ++j)
        {
          const unsigned int base = vector_index[particles[j]];
          for (unsigned int c = 0; c < 3; ++c)
            vector.local_element(base + c) += buffer[j][c];
        }
    }



    void
    EFGExplicitSystem::apply_constraints(DistributedVector &acceleration) const
    {
      for (const unsigned int i : constrained)
        acceleration.local_element(vector_index[i]) = 0;
    }



    double
    EFGExplicitSystem::stable_time_step() const
    {
      const double c =
        Utilities::MPI::max(material->max_dilatational_wave_speed(
                              make_array_view(states)),
                            tria.get_communicator());
      return min_spacing / c;
    }



    void
    EFGExplicitSystem::initial_velocity(DistributedVector &velocity) const
    {
      velocity = 0;
      if (velocity_field)
        for (unsigned int i = 0; i < particle_set.n_locally_owned(); ++i)
          {
            const Tensor<1, 3> v = velocity_field(particle_set.position(i));
            for (unsigned int c = 0; c < 3; ++c)
              velocity.local_element(vector_index[i] + c) = v[c];
          }
    }



    void
    EFGExplicitSystem::set_initial_velocity(
      std::function<Tensor<1, 3>(const Point<3> &)> field)
    {
      velocity_field = std::move(field);
    }



    template <typename Function>
    void
    EFGExplicitSystem::for_each_entry_of_point(const unsigned int q,
                                               const Function    &f) const
    {
      // The group of q: the last group starting at or before it.
      const unsigned int g = std::upper_bound(cells.group_point_start.begin(),
                                              cells.group_point_start.end(),
                                              q) -
                             cells.group_point_start.begin() - 1;
      const unsigned int *particles =
        cells.group_particles.data() + cells.group_particle_start[g];
      for (unsigned int e = cells.entry_start[q]; e < cells.entry_start[q + 1];
           ++e)
        f(particles[cells.entry_local[e]], cells.values[e]);
    }



    SymmetricTensor<2, 3>
    EFGExplicitSystem::cauchy_stress(const unsigned int q) const
    {
      return Material::cauchy_stress(states[q], F_old[q]);
    }



    double
    EFGExplicitSystem::support_radius_at(const unsigned int q) const
    {
      double       sum = 0;
      unsigned int n   = 0;
      for_each_entry_of_point(q, [&](const unsigned int i, const double) {
        sum += particle_set.support_radius(i);
        ++n;
      });
      return n > 0 ? sum / n : 0.;
    }



    Tensor<1, 3>
    EFGExplicitSystem::point_displacement(const unsigned int q) const
    {
      Tensor<1, 3> u;
      for_each_entry_of_point(q, [&](const unsigned int i, const double N) {
        for (unsigned int c = 0; c < 3; ++c)
          u[c] += N * u_ghosted.local_element(vector_index[i] + c);
      });
      return u;
    }



    void
    EFGExplicitSystem::deactivate(const unsigned int q)
    {
      Assert(stabilisation == 0,
             ExcMessage("Points of the stabilised nodal integration cannot "
                        "be deactivated (fracture needs cell Gauss points)"));
      active[q]                  = false;
      states[q].kirchhoff_stress = 0;
      P[q]                       = 0;
    }



    unsigned int
    EFGExplicitSystem::rebuild_near(const std::vector<BoundingBox<3>> &regions,
                                    const double conditioning_ratio)
    {
      const unsigned int n_rebuilt = cells.update(regions);
      faces.update(regions);
      if (stabilisation > 0)
        initialize_stabilisation();
      if (u_ghosted.size() > 0)
        deformation_gradients(cells, u_ghosted, F_old);
      for (unsigned int q = 0; q < cells.n_points(); ++q)
        if (active[q] &&
            (cells.status[q] == EFG::MLSStatus::shepard ||
             cells.status[q] == EFG::MLSStatus::removed ||
             cells.rcond[q] < conditioning_ratio * initial_rcond[q]))
          deactivate(q);
      return n_rebuilt;
    }



    types::global_dof_index
    EFGExplicitSystem::n_quadrature_points() const
    {
      return Utilities::MPI::sum<types::global_dof_index>(
        cells.n_points(), tria.get_communicator());
    }



    double
    EFGExplicitSystem::material_volume() const
    {
      double volume = 0;
      for (const double w : cells.JxW)
        volume += w;
      return Utilities::MPI::sum(volume, tria.get_communicator());
    }



    types::global_dof_index
    EFGExplicitSystem::n_constrained_particles() const
    {
      return Utilities::MPI::sum<types::global_dof_index>(
        constrained.size(), tria.get_communicator());
    }



    std::vector<double>
    EFGExplicitSystem::project_to_particles(
      const std::vector<double> &point_values,
      const unsigned int         n_components) const
    {
      // ceil((n + 1) / 3) 3-component particle vectors carry the weighted
      // sums and the weight; ghost contributions go to the owners by
      // compress(add), the owners' results back by update_ghost_values().
      const unsigned int             n_vectors = (n_components + 3) / 3;
      std::vector<DistributedVector> sums(n_vectors);
      for (DistributedVector &vector : sums)
        initialize_vector(vector);
      const auto slot = [&](const unsigned int i,
                            const unsigned int k) -> double & {
        return sums[k / 3].local_element(vector_index[i] + k % 3);
      };
      for (unsigned int g = 0; g < cells.n_groups(); ++g)
        for_each_entry(cells,
                       g,
                       [&](const unsigned int i,
                           const double       N,
                           const Tensor<1, 3> &,
                           const unsigned int q) {
                         const double w = N * cells.JxW[q];
                         for (unsigned int k = 0; k < n_components; ++k)
                           slot(i, k) += w * point_values[q * n_components + k];
                         slot(i, n_components) += w;
                       });
      for (DistributedVector &vector : sums)
        vector.compress(VectorOperation::add);
      for (unsigned int i = 0; i < particle_set.n_locally_owned(); ++i)
        {
          const double w = slot(i, n_components);
          const double s = w != 0 ? 1. / w : 0.;
          for (unsigned int k = 0; k < n_components; ++k)
            slot(i, k) *= s;
        }
      for (DistributedVector &vector : sums)
        vector.update_ghost_values();
      std::vector<double> result(particle_set.n_local() * n_components);
      for (unsigned int i = 0; i < particle_set.n_local(); ++i)
        for (unsigned int k = 0; k < n_components; ++k)
          result[i * n_components + k] = slot(i, k);
      return result;
    }



    std::vector<std::array<double, 4>>
    EFGExplicitSystem::particle_fields() const
    {
      std::vector<double> values(4 * cells.n_points());
      for (unsigned int q = 0; q < cells.n_points(); ++q)
        {
          // F_old holds the deformation gradient of the current stress.
          const SymmetricTensor<2, 3> sigma = cauchy_stress(q);
          values[4 * q]                     = Material::von_mises_stress(sigma);
          values[4 * q + 1]                 = eigenvalues(sigma)[0];
          values[4 * q + 2] = states[q].equivalent_plastic_strain;
          values[4 * q + 3] = states[q].temperature;
        }
      const std::vector<double> projected = project_to_particles(values, 4);
      std::vector<std::array<double, 4>> result(particle_set.n_locally_owned());
      for (unsigned int i = 0; i < result.size(); ++i)
        for (unsigned int k = 0; k < 4; ++k)
          result[i][k] = projected[4 * i + k];
      return result;
    }



    std::vector<SymmetricTensor<2, 3>>
    EFGExplicitSystem::smoothed_stresses() const
    {
      std::vector<double> values(6 * cells.n_points());
      for (unsigned int q = 0; q < cells.n_points(); ++q)
        {
          const SymmetricTensor<2, 3> sigma = cauchy_stress(q);
          for (unsigned int k = 0; k < 6; ++k)
            values[6 * q + k] = sigma.access_raw_entry(k);
        }
      const std::vector<double> projected = project_to_particles(values, 6);
      std::vector<SymmetricTensor<2, 3>> result(cells.n_points());
      for (unsigned int g = 0; g < cells.n_groups(); ++g)
        for_each_entry(cells,
                       g,
                       [&](const unsigned int i,
                           const double       N,
                           const Tensor<1, 3> &,
                           const unsigned int q) {
                         for (unsigned int k = 0; k < 6; ++k)
                           result[q].access_raw_entry(k) +=
                             N * projected[6 * i + k];
                       });
      return result;
    }



    void
    EFGExplicitSystem::evaluate(const EFG::ShapeTable<3> &table,
                                const unsigned int        g,
                                const DistributedVector  &vector,
                                Tensor<1, 3>             &value,
                                Tensor<2, 3>             *gradient) const
    {
      value = 0;
      if (gradient)
        *gradient = 0;
      for_each_entry(table,
                     g,
                     [&](const unsigned int  i,
                         const double        N,
                         const Tensor<1, 3> &dN,
                         const unsigned int) {
                       Tensor<1, 3> uI;
                       for (unsigned int c = 0; c < 3; ++c)
                         uI[c] = vector.local_element(vector_index[i] + c);
                       value += N * uI;
                       if (gradient)
                         *gradient += outer_product(uI, dN);
                     });
    }
  } // namespace Solvers
} // namespace meshfrac
