#ifndef meshfrac_efg_solid_efg_gauge_probes_h
#define meshfrac_efg_solid_efg_gauge_probes_h

#include <deal.II/distributed/tria.h>
#include <meshfrac/efg/shape_table.h>
#include <meshfrac/efg/visibility.h>
#include <meshfrac/efg_solid/efg_explicit_system.h>
#include <meshfrac/efg_solid/efg_static_solver.h>
#include <meshfrac/postprocess/strain_gauges.h>

namespace meshfrac
{
  namespace EFGSolid
  {
    /**
     * The strain gauges' view of an EFGExplicitSystem: each gauge point is
     * evaluated by the lowest rank whose locally owned cell contains it,
     * with the MLS functions of a shape table on the system's particles
     * (which the fracture model updates when cracks grow: shape_table()).
     */
    class ExplicitGaugeProbe : public Postprocess::GaugeProbe
    {
    public:
      /// Gauges of @p system on @p tria, seen through @p visibility (may be
      /// null); all must outlive this object.
      ExplicitGaugeProbe(
        const dealii::parallel::distributed::Triangulation<3> &tria,
        const EFGExplicitSystem                               &system,
        const EFG::Visibility<3>                              *visibility,
        double conditioning_threshold);

      std::vector<bool>
      locate(const std::vector<dealii::Point<3>> &points,
             const std::vector<std::string>      &names) override;

      std::vector<dealii::Tensor<2, 3>>
      deformation_gradients() const override;

      /// The shape table of the gauges owned here (for crack updates).
      EFG::ShapeTable<3> &
      shape_table()
      {
        return table;
      }

    private:
      const dealii::parallel::distributed::Triangulation<3> &tria;
      const EFGExplicitSystem                               &system;
      const EFG::Visibility<3>                              *visibility;
      const double                                           threshold;
      EFG::ShapeTable<3>                                     table;
    };



    /**
     * The strain gauges' view of an EFGStaticSolver's solution: rank 0
     * evaluates every gauge (EFGStaticSolver::evaluate() gives the values
     * on all ranks).
     */
    class StaticGaugeProbe : public Postprocess::GaugeProbe
    {
    public:
      /// Gauges of the solution of @p solver (which must outlive this),
      /// whose triangulation has the communicator @p comm.
      StaticGaugeProbe(const EFGStaticSolver &solver, MPI_Comm comm);

      std::vector<bool>
      locate(const std::vector<dealii::Point<3>> &points,
             const std::vector<std::string>      &names) override;

      std::vector<dealii::Tensor<2, 3>>
      deformation_gradients() const override;

    private:
      const EFGStaticSolver        &solver;
      const bool                    root;
      std::vector<dealii::Point<3>> points;
    };
  } // namespace EFGSolid
} // namespace meshfrac

#endif
