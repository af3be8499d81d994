#ifndef meshfrac_shell_solution_series_h
#define meshfrac_shell_solution_series_h

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/vector.h>
#include <functional>
#include <meshfrac/shell/element_matrices.h>
#include <meshfrac/shell/shell_model.h>
#include <string>
#include <utility>
#include <vector>

namespace meshfrac
{
  namespace Shell
  {
    /**
     * The per-cell fields of a shell solution output (one value per active
     * cell; only the locally owned cells' are used).
     */
    struct CellFields
    {
      /// Largest von Mises stress of the cell [Pa].
      dealii::Vector<double> effective_stress;
      /// Largest max principal Cauchy stress of the cell [Pa].
      dealii::Vector<double> max_principal_stress;
      /// Largest equivalent plastic strain of the cell.
      dealii::Vector<double> equivalent_plastic_strain;
      /// Largest temperature of the cell [K].
      dealii::Vector<double> temperature;
      /// Damage of the cell (explicit solver: 1 if eroded, else 0).
      dealii::Vector<double> damage;
    };

    /**
     * The CellFields of an elastic state: the largest von Mises and max
     * principal stress (stress @p C times local_strain()) of the fibre at
     * the centre of each locally owned cell (bottom, middle and top),
     * equivalent plastic strain 0, temperature @p temperature and damage
     * @p damage (or 0 if empty); @p values gives the element values of a
     * cell.
     */
    CellFields
    elastic_cell_fields(
      const ShellModel                    &model,
      const dealii::SymmetricTensor<4, 3> &C,
      const std::function<ElementValues(const ShellModel::CellIterator &)>
                                   &values,
      double                        temperature,
      const dealii::Vector<double> &damage = {});

    /**
     * A time series of shell solutions: solution_NNNN.pvtu (a .vtu per
     * rank) and solution.pvd listing all times, in a directory. Nodal
     * fields: displacement (vector), rotation_alpha, rotation_beta, and
     * their rates velocity, rate_alpha, rate_beta; the CellFields per cell.
     */
    class SolutionSeries
    {
    public:
      /// A series in @p directory, written by the ranks of @p comm.
      SolutionSeries(const std::string &directory, const MPI_Comm comm);

      /**
       * Write the state at @p time: @p displacement and @p velocity are
       * dof vectors of @p dof_handler (FESystem(FE_Q<2,3>(1)^5)) with the
       * values of the locally owned cells' dofs. Collective.
       */
      template <typename VectorType>
      void
      write(double                          time,
            const dealii::DoFHandler<2, 3> &dof_handler,
            const VectorType               &displacement,
            const VectorType               &velocity,
            const CellFields               &fields);

    private:
      const std::string                           directory;
      const MPI_Comm                              comm;
      std::vector<std::pair<double, std::string>> records;
    };
  } // namespace Shell
} // namespace meshfrac

#endif
