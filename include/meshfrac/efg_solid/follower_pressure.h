#ifndef meshfrac_efg_solid_follower_pressure_h
#define meshfrac_efg_solid_follower_pressure_h

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/tensor.h>
#include <deal.II/distributed/tria.h>
#include <memory>
#include <meshfrac/efg/efg_parameters.h>
#include <meshfrac/efg/neighbour_search.h>
#include <meshfrac/efg/particle_set.h>
#include <meshfrac/efg/shape_table.h>
#include <meshfrac/efg/visibility.h>
#include <meshfrac/efg_solid/particle_coefficients.h>
#include <meshfrac/loading/pressure_history.h>
#include <meshfrac/time_integration/explicit_system.h>
#include <vector>

namespace meshfrac
{
  namespace EFGSolid
  {
    /**
     * The pressure of a PressureHistory on the inner surface (boundary id
     * inner_surface) of the EFG solid as a follower load (doc/theory.md section
     * 5.5): at every pressure point
     *
     *   t dA = -p J F^-T N dA0
     *
     * (Nanson's formula; N the outward reference normal, so that a positive
     * internal pressure pushes the wall outwards), p evaluated at the
     * reference axial position of the point, and the external force
     * f_I = sum N_I t dA.
     *
     * The pressure points are the face quadrature points on the inner
     * surface (a face shape table of their own), or with nodal integration
     * on particles at the mesh vertices the inner-surface particles, points
     * of the cell table, each with its share N dA0 of the area
     * (ParticleSet::boundary_area_vectors()) and the F of its nodal point.
     */
    class FollowerPressure
    {
    public:
      /**
       * Find the pressure points on @p tria for the EFG @p parameters: the
       * inner-surface particles among the points of @p cells (nodal
       * integration on mesh-vertex particles), else the face quadrature
       * points, whose shape functions are computed with @p search and
       * @p visibility (may be null). All arguments but
       * @p pressure_history must outlive this object. Collective.
       */
      FollowerPressure(
        const dealii::parallel::distributed::Triangulation<3> &tria,
        const EFG::EFGParameters                              &parameters,
        const EFG::ParticleSet<3>                             &particles,
        const EFG::NeighbourSearch<3>                         &search,
        const EFG::Visibility<3>                              *visibility,
        const EFG::ShapeTable<3>                              &cells,
        const ParticleCoefficients                            &coefficients,
        std::unique_ptr<Loading::PressureHistory> pressure_history);

      /**
       * Set @p external_force to the follower load at time @p time for the
       * ghosted displacement @p u, whose deformation gradients at the points
       * of the cell table are @p cell_F (read at the inner-surface
       * particles). Collective.
       */
      void
      assemble(double                                    time,
               const TimeIntegration::DistributedVector &u,
               const std::vector<dealii::Tensor<2, 3>>  &cell_F,
               TimeIntegration::DistributedVector       &external_force);

      /// Recompute the shape functions of the face points that can see one
      /// of @p regions (new obstacles in the visibility).
      void
      rebuild_near(const std::vector<dealii::BoundingBox<3>> &regions);

    private:
      /// Nodal integration: the inner-surface particles of @p particles.
      void
      add_surface_particles(
        const dealii::parallel::distributed::Triangulation<3> &tria,
        const EFG::ParticleSet<3>                             &particles);

      /// The quadrature points of the inner-surface faces of the owned
      /// cells of @p tria.
      void
      add_surface_face_points(
        const dealii::parallel::distributed::Triangulation<3> &tria);

      /// Append a pressure point: point @p table_point of group
      /// @p point_group of the table, carrying the reference area @p area
      /// with the outward unit normal @p unit_normal.
      void
      add_point(unsigned int                point_group,
                unsigned int                table_point,
                double                      area,
                const dealii::Tensor<1, 3> &unit_normal);

      /// True if the pressure points are face points (false: particles).
      bool
      at_faces() const
      {
        return table == &faces;
      }

      const ParticleCoefficients               &coefficients;
      std::unique_ptr<Loading::PressureHistory> pressure;
      /// The face quadrature points (unused with particles).
      EFG::ShapeTable<3> faces;
      /// The table of the pressure points (faces or the cell table).
      const EFG::ShapeTable<3> *table = nullptr;
      /// Per pressure point: its group and index in the table, the
      /// reference area dA0 it carries, its outward unit normal N and its
      /// axial position.
      std::vector<unsigned int>         group, point;
      std::vector<double>               weight;
      std::vector<dealii::Tensor<1, 3>> normal;
      std::vector<double>               axial_position;
      /// Per pressure point: F (face points only) and the pressure of the
      /// current step.
      std::vector<dealii::Tensor<2, 3>> F;
      std::vector<double>               p;
    };
  } // namespace EFGSolid
} // namespace meshfrac

#endif
