#ifndef meshfrac_shell_shell_gauge_probes_h
#define meshfrac_shell_shell_gauge_probes_h

#include <meshfrac/postprocess/strain_gauges.h>
#include <meshfrac/shell/shell_explicit_system.h>
#include <meshfrac/shell/shell_static_solver.h>

namespace meshfrac
{
  namespace Shell
  {
    /**
     * The strain gauges' view of a ShellExplicitSystem: a gauge point is
     * located on the nearest element of the mid-surface
     * (locate_on_mid_surface()) and read at t = 0 by the rank that owns
     * that element.
     */
    class ExplicitGaugeProbe : public Postprocess::GaugeProbe
    {
    public:
      /// Gauges of @p system (which must outlive this object).
      explicit ExplicitGaugeProbe(const ShellExplicitSystem &system);

      std::vector<bool>
      locate(const std::vector<dealii::Point<3>> &points,
             const std::vector<std::string>      &names) override;

      std::vector<dealii::Tensor<2, 3>>
      deformation_gradients() const override;

    private:
      const ShellExplicitSystem &system;
      /// The elements and natural coordinates of the gauges owned here.
      std::vector<std::pair<ShellExplicitSystem::CellIterator, dealii::Point<2>>>
        owned;
    };



    /**
     * The strain gauges' view of a ShellStaticSolver's solution: every rank
     * locates the gauges on the nearest element (ShellStaticSolver::locate(),
     * which sees every cell of the shared triangulation), rank 0 reads them
     * at t = 0.
     */
    class StaticGaugeProbe : public Postprocess::GaugeProbe
    {
    public:
      /// Gauges of @p solver (which must outlive this object) on a
      /// triangulation with the communicator @p comm.
      StaticGaugeProbe(const ShellStaticSolver &solver, MPI_Comm comm);

      std::vector<bool>
      locate(const std::vector<dealii::Point<3>> &points,
             const std::vector<std::string>      &names) override;

      std::vector<dealii::Tensor<2, 3>>
      deformation_gradients() const override;

    private:
      const ShellStaticSolver &solver;
      const bool               root;
      std::vector<std::pair<ShellStaticSolver::CellIterator, dealii::Point<2>>>
        located;
    };
  } // namespace Shell
} // namespace meshfrac

#endif
