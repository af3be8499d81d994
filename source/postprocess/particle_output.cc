#include <deal.II/base/data_out_base.h>
#include <fstream>
#include <meshfrac/postprocess/particle_output.h>
#include <tuple>

namespace meshfrac
{
  namespace Postprocess
  {
    namespace
    {
      /// Vertex patches (dim 0) with their data, for DataOutInterface.
      class PointCloud : public dealii::DataOutInterface<0, 3>
      {
      public:
        using Range = std::tuple<
          unsigned int,
          unsigned int,
          std::string,
          dealii::DataComponentInterpretation::DataComponentInterpretation>;

        std::vector<dealii::DataOutBase::Patch<0, 3>> patches;
        std::vector<std::string>                      names;
        /// The vector fields: first and last component, name.
        std::vector<Range> ranges;

      private:
        const std::vector<dealii::DataOutBase::Patch<0, 3>> &
        get_patches() const override
        {
          return patches;
        }

        std::vector<std::string>
        get_dataset_names() const override
        {
          return names;
        }

        std::vector<Range>
        get_nonscalar_data_ranges() const override
        {
          return ranges;
        }
      };
    } // namespace



    ParticleOutput::ParticleOutput(const std::string &directory,
                                   const std::string &name,
                                   const MPI_Comm    &comm)
      : directory(directory)
      , name(name)
      , comm(comm)
    {
    }



    void
    ParticleOutput::write(
      const double                         time,
      const std::vector<dealii::Point<3>> &positions,
      const std::vector<
        std::pair<std::string, std::vector<dealii::Tensor<1, 3>>>>   &vectors,
      const std::vector<std::pair<std::string, std::vector<double>>> &scalars)
    {
      PointCloud         cloud;
      const unsigned int n_components = 3 * vectors.size() + scalars.size();
      for (const auto &[field, values] : vectors)
        {
          cloud.ranges.emplace_back(
            cloud.names.size(),
            cloud.names.size() + 2,
            field,
            dealii::DataComponentInterpretation::component_is_part_of_vector);
          for (unsigned int c = 0; c < 3; ++c)
            cloud.names.push_back(field);
        }
      for (const auto &[field, values] : scalars)
        cloud.names.push_back(field);

      cloud.patches.resize(positions.size());
      for (unsigned int i = 0; i < positions.size(); ++i)
        {
          auto &patch       = cloud.patches[i];
          patch.vertices[0] = positions[i];
          patch.patch_index = i;
          patch.data.reinit(n_components, 1);
          unsigned int k = 0;
          for (const auto &field : vectors)
            for (unsigned int c = 0; c < 3; ++c)
              patch.data(k++, 0) = field.second[i][c];
          for (const auto &field : scalars)
            patch.data(k++, 0) = field.second[i];
        }

      const std::string record = cloud.write_vtu_with_pvtu_record(
        directory + "/", name, times_and_names.size(), comm, 4);
      times_and_names.emplace_back(time, record);
      if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::ofstream pvd(directory + "/" + name + ".pvd");
          dealii::DataOutBase::write_pvd_record(pvd, times_and_names);
        }
    }
  } // namespace Postprocess
} // namespace meshfrac
