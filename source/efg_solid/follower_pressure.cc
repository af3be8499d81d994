#include <deal.II/base/geometry_info.h>
#include <deal.II/lac/vector_operation.h>
#include <meshfrac/efg_solid/follower_pressure.h>
#include <meshfrac/geometry/boundary_ids.h>
#include <utility>

namespace meshfrac
{
  namespace EFGSolid
  {
    using namespace dealii;
    using TimeIntegration::DistributedVector;



    FollowerPressure::FollowerPressure(
      const parallel::distributed::Triangulation<3> &tria,
      const EFG::EFGParameters                      &parameters,
      const EFG::ParticleSet<3>                     &particles,
      const EFG::NeighbourSearch<3>                 &search,
      const EFG::Visibility<3>                      *visibility,
      const EFG::ShapeTable<3>                      &cells,
      const ParticleCoefficients                    &coefficients,
      std::unique_ptr<Loading::PressureHistory>      pressure_history)
      : coefficients(coefficients)
      , pressure(std::move(pressure_history))
    {
      if (parameters.integration ==
            EFG::EFGParameters::Integration::particles &&
          parameters.particle_placement ==
            EFG::EFGParameters::ParticlePlacement::mesh_vertices)
        {
          // Nodal integration of the load too.
          table = &cells;
          add_surface_particles(tria, particles);
        }
      else
        {
          table = &faces;
          faces.reinit_boundary_faces(tria, parameters.face_order());
          faces.compute(search, visibility, parameters.conditioning_threshold);
          add_surface_face_points(tria);
        }
      p.resize(axial_position.size());
      if (at_faces())
        F.resize(axial_position.size());
    }



    void
    FollowerPressure::add_surface_particles(
      const parallel::distributed::Triangulation<3> &tria,
      const EFG::ParticleSet<3>                     &particles)
    {
      // Each inner-surface particle with its share of the area.
      const std::vector<Tensor<1, 3>> areas =
        particles.boundary_area_vectors(tria,
                                        Geometry::BoundaryIds::inner_surface);
      for (unsigned int i = 0; i < particles.n_locally_owned(); ++i)
        if (areas[i].norm_square() > 0)
          add_point(i, i, areas[i].norm(), areas[i] / areas[i].norm());
    }



    void
    FollowerPressure::add_surface_face_points(
      const parallel::distributed::Triangulation<3> &tria)
    {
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
                  for (unsigned int q = faces.group_point_start[g];
                       q < faces.group_point_start[g + 1];
                       ++q)
                    add_point(g, q, faces.JxW[q], faces.normals[q]);
              }
    }



    void
    FollowerPressure::add_point(const unsigned int  point_group,
                                const unsigned int  table_point,
                                const double        area,
                                const Tensor<1, 3> &unit_normal)
    {
      group.push_back(point_group);
      point.push_back(table_point);
      weight.push_back(area);
      normal.push_back(unit_normal);
      axial_position.push_back(table->points[table_point][0]);
    }



    void
    FollowerPressure::assemble(const double                     time,
                               const DistributedVector         &u,
                               const std::vector<Tensor<2, 3>> &cell_F,
                               DistributedVector               &external_force)
    {
      // t dA = -p J F^-T N dA0, once per point, then N_I t dA per entry.
      external_force = 0;
      if (at_faces())
        for (unsigned int k = 0; k < point.size(); ++k)
          if (k == 0 || group[k] != group[k - 1])
            coefficients.gather_group(faces, group[k], u, F.data() + k);
      pressure->prepare(time);
      pressure->pressures(make_array_view(std::as_const(axial_position)),
                          time,
                          make_array_view(p));
      // Per group of the table: the points' N_I t dA into the buffer, then
      // once into the vector.
      for (unsigned int k0 = 0, k1 = 0; k0 < point.size(); k0 = k1)
        {
          const unsigned int g = group[k0];
          coefficients.scatter_group(
            *table,
            g,
            external_force,
            [&](const ArrayView<Tensor<1, 3>> &buffer) {
              for (k1 = k0; k1 < point.size() && group[k1] == g; ++k1)
                {
                  const Tensor<2, 3> &F_k =
                    at_faces() ? F[k1] : cell_F[point[k1]];
                  const Tensor<1, 3> t = -p[k1] * determinant(F_k) *
                                         weight[k1] *
                                         (transpose(invert(F_k)) * normal[k1]);
                  const unsigned int q = point[k1];
                  for (unsigned int e = table->entry_start[q];
                       e < table->entry_start[q + 1];
                       ++e)
                    buffer[table->entry_local[e]] += table->values[e] * t;
                }
            });
        }
      external_force.compress(VectorOperation::add);
    }



    void
    FollowerPressure::rebuild_near(const std::vector<BoundingBox<3>> &regions)
    {
      if (at_faces())
        faces.update(regions);
    }
  } // namespace EFGSolid
} // namespace meshfrac
