#include <deal.II/base/mpi.h>
#include <meshfrac/shell/mid_surface_locator.h>
#include <meshfrac/shell/shell_gauge_probes.h>

namespace meshfrac
{
  namespace Shell
  {
    using namespace dealii;

    ExplicitGaugeProbe::ExplicitGaugeProbe(const ShellExplicitSystem &system)
      : system(system)
    {}



    std::vector<bool>
    ExplicitGaugeProbe::locate(const std::vector<Point<3>> &points,
                               const std::vector<std::string> &)
    {
      std::vector<bool> here;
      for (const Point<3> &point : points)
        {
          const auto location = locate_on_mid_surface(system.model(), point);
          here.push_back(location.first->is_locally_owned());
          if (here.back())
            owned.push_back(location);
        }
      return here;
    }



    std::vector<Tensor<2, 3>>
    ExplicitGaugeProbe::deformation_gradients() const
    {
      std::vector<Tensor<2, 3>> F;
      for (const auto &[cell, rs] : owned)
        F.push_back(system.deformation_gradient(cell, rs[0], rs[1], 0));
      return F;
    }



    StaticGaugeProbe::StaticGaugeProbe(const ShellStaticSolver &solver,
                                       const MPI_Comm           comm)
      : solver(solver)
      , root(Utilities::MPI::this_mpi_process(comm) == 0)
    {}



    std::vector<bool>
    StaticGaugeProbe::locate(const std::vector<Point<3>> &points,
                             const std::vector<std::string> &)
    {
      // Every rank locates (an error is then thrown on all of them).
      for (const Point<3> &point : points)
        located.push_back(solver.locate(point));
      return std::vector<bool>(points.size(), root);
    }



    std::vector<Tensor<2, 3>>
    StaticGaugeProbe::deformation_gradients() const
    {
      std::vector<Tensor<2, 3>> F;
      if (root)
        for (const auto &[cell, rs] : located)
          F.push_back(unit_symmetric_tensor<3>() +
                      solver.displacement_gradient(cell, rs, 0));
      return F;
    }
  } // namespace Shell
} // namespace meshfrac
