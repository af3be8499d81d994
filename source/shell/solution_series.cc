#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/numerics/data_out.h>
#include <fstream>
#include <limits>
#include <meshfrac/material/material_point_state.h>
#include <meshfrac/shell/solution_series.h>

namespace meshfrac
{
  namespace Shell
  {
    using namespace dealii;

    CellFields
    elastic_cell_fields(
      const ShellModel            &model,
      const SymmetricTensor<4, 3> &C,
      const std::function<ElementValues(const ShellModel::CellIterator &)>
                           &values,
      const double          temperature,
      const Vector<double> &damage)
    {
      const unsigned int n = model.get_triangulation().n_active_cells();
      CellFields         fields;
      fields.effective_stress.reinit(n);
      fields.max_principal_stress.reinit(n);
      fields.equivalent_plastic_strain.reinit(n);
      fields.temperature.reinit(n);
      fields.temperature = temperature;
      fields.damage      = damage.size() == n ? damage : Vector<double>(n);
      for (const auto &cell : model.get_triangulation().active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const unsigned int  c         = cell->active_cell_index();
            const ShellElement  element   = model.element(cell);
            const ElementValues u         = values(cell);
            double             &von_mises = fields.effective_stress[c],
                   &principal             = fields.max_principal_stress[c];
            von_mises = principal = -std::numeric_limits<double>::max();
            for (const double t : {-1., 0., 1.})
              {
                const SymmetricTensor<2, 3> sigma =
                  C * local_strain(element, u, 0, 0, t);
                von_mises =
                  std::max(von_mises, Material::von_mises_stress(sigma));
                principal = std::max(principal, eigenvalues(sigma)[0]);
              }
          }
      return fields;
    }



    SolutionSeries::SolutionSeries(const std::string &directory,
                                   const MPI_Comm     comm)
      : directory(directory)
      , comm(comm)
    {
    }



    template <typename VectorType>
    void
    SolutionSeries::write(const double            time,
                          const DoFHandler<2, 3> &dof_handler,
                          const VectorType       &displacement,
                          const VectorType       &velocity,
                          const CellFields       &fields)
    {
      std::vector<DataComponentInterpretation::DataComponentInterpretation>
        interpretation(
          3, DataComponentInterpretation::component_is_part_of_vector);
      interpretation.resize(5,
                            DataComponentInterpretation::component_is_scalar);
      DataOut<2, 3> data_out;
      data_out.attach_dof_handler(dof_handler);
      data_out.add_data_vector(displacement,
                               std::vector<std::string>{"displacement",
                                                        "displacement",
                                                        "displacement",
                                                        "rotation_alpha",
                                                        "rotation_beta"},
                               DataOut<2, 3>::type_dof_data,
                               interpretation);
      data_out.add_data_vector(velocity,
                               std::vector<std::string>{"velocity",
                                                        "velocity",
                                                        "velocity",
                                                        "rate_alpha",
                                                        "rate_beta"},
                               DataOut<2, 3>::type_dof_data,
                               interpretation);
      data_out.add_data_vector(fields.effective_stress, "effective_stress");
      data_out.add_data_vector(fields.max_principal_stress,
                               "max_principal_stress");
      data_out.add_data_vector(fields.equivalent_plastic_strain,
                               "equivalent_plastic_strain");
      data_out.add_data_vector(fields.temperature, "temperature");
      data_out.add_data_vector(fields.damage, "damage");
      data_out.build_patches();
      records.emplace_back(time,
                           data_out.write_vtu_with_pvtu_record(directory + "/",
                                                               "solution",
                                                               records.size(),
                                                               comm,
                                                               4));
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::ofstream pvd(directory + "/solution.pvd");
          DataOutBase::write_pvd_record(pvd, records);
        }
    }



    template void
    SolutionSeries::write(double,
                          const DoFHandler<2, 3> &,
                          const Vector<double> &,
                          const Vector<double> &,
                          const CellFields &);
    template void
    SolutionSeries::write(double,
                          const DoFHandler<2, 3> &,
                          const LinearAlgebra::distributed::Vector<double> &,
                          const LinearAlgebra::distributed::Vector<double> &,
                          const CellFields &);
  } // namespace Shell
} // namespace meshfrac
