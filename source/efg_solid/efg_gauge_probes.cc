#include <deal.II/base/mpi.h>
#include <meshfrac/efg_solid/efg_gauge_probes.h>
#include <stdexcept>

namespace meshfrac
{
  namespace EFGSolid
  {
    using namespace dealii;

    ExplicitGaugeProbe::ExplicitGaugeProbe(
      const parallel::distributed::Triangulation<3> &tria,
      const EFGExplicitSystem                       &system,
      const EFG::Visibility<3>                      *visibility,
      const double                                   conditioning_threshold)
      : tria(tria)
      , system(system)
      , visibility(visibility)
      , threshold(conditioning_threshold)
    {}



    std::vector<bool>
    ExplicitGaugeProbe::locate(const std::vector<Point<3>>    &points,
                               const std::vector<std::string> &names)
    {
      const MPI_Comm        comm = tria.get_communicator();
      const unsigned int    rank = Utilities::MPI::this_mpi_process(comm);
      std::vector<bool>     here;
      std::vector<Point<3>> owned_points;
      for (unsigned int k = 0; k < points.size(); ++k)
        {
          bool found = false;
          for (const auto &cell : tria.active_cell_iterators())
            if (cell->is_locally_owned() && cell->point_inside(points[k]))
              {
                found = true;
                break;
              }
          const unsigned int owner = Utilities::MPI::min(
            found ? rank : numbers::invalid_unsigned_int, comm);
          if (owner == numbers::invalid_unsigned_int)
            throw std::runtime_error("Output/Gauge points: gauge '" +
                                     names[k] +
                                     "' lies in no cell of the mesh");
          here.push_back(owner == rank);
          if (owner == rank)
            owned_points.push_back(points[k]);
        }
      table.reinit_points(owned_points);
      table.compute(system.neighbour_search(), visibility, threshold);
      return here;
    }



    std::vector<Tensor<2, 3>>
    ExplicitGaugeProbe::deformation_gradients() const
    {
      std::vector<Tensor<2, 3>> F(table.n_groups());
      for (unsigned int g = 0; g < F.size(); ++g)
        {
          Tensor<1, 3> u;
          Tensor<2, 3> grad;
          system.evaluate(table, g, system.ghosted_displacement(), u, &grad);
          F[g] = unit_symmetric_tensor<3>() + grad;
        }
      return F;
    }



    StaticGaugeProbe::StaticGaugeProbe(const EFGStaticSolver &solver,
                                       const MPI_Comm         comm)
      : solver(solver)
      , root(Utilities::MPI::this_mpi_process(comm) == 0)
    {}



    std::vector<bool>
    StaticGaugeProbe::locate(const std::vector<Point<3>> &gauge_points,
                             const std::vector<std::string> &)
    {
      points = gauge_points;
      return std::vector<bool>(points.size(), root);
    }



    std::vector<Tensor<2, 3>>
    StaticGaugeProbe::deformation_gradients() const
    {
      std::vector<Tensor<1, 3>> u;
      std::vector<Tensor<2, 3>> grad_u;
      solver.evaluate(points, u, grad_u);
      std::vector<Tensor<2, 3>> F;
      if (root)
        for (const auto &grad : grad_u)
          F.push_back(unit_symmetric_tensor<3>() + grad);
      return F;
    }
  } // namespace EFGSolid
} // namespace meshfrac
