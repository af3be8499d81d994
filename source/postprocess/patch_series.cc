#include <deal.II/base/data_out_base.h>
#include <fstream>
#include <meshfrac/postprocess/patch_series.h>
#include <tuple>

namespace meshfrac
{
  namespace Postprocess
  {
    namespace
    {
      /// Patches with their data, for DataOutInterface.
      template <int patch_dim>
      class PatchCollection : public dealii::DataOutInterface<patch_dim, 3>
      {
      public:
        using Range = std::tuple<
          unsigned int,
          unsigned int,
          std::string,
          dealii::DataComponentInterpretation::DataComponentInterpretation>;

        std::vector<dealii::DataOutBase::Patch<patch_dim, 3>> patches;
        std::vector<std::string>                              names;
        /// The vector fields: first and last component, name.
        std::vector<Range> ranges;

      private:
        const std::vector<dealii::DataOutBase::Patch<patch_dim, 3>> &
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



    template <int patch_dim>
    PatchSeries<patch_dim>::PatchSeries(const std::string &directory,
                                        const std::string &name,
                                        const MPI_Comm    &comm)
      : directory(directory)
      , name(name)
      , comm(comm)
    {
    }



    template <int patch_dim>
    void
    PatchSeries<patch_dim>::write(const double             time,
                                  const std::vector<Item> &items,
                                  const VectorFields      &vectors,
                                  const ScalarFields      &scalars)
    {
      PatchCollection<patch_dim> collection;
      const unsigned int n_components = 3 * vectors.size() + scalars.size();
      for (const auto &[field, values] : vectors)
        {
          collection.ranges.emplace_back(
            collection.names.size(),
            collection.names.size() + 2,
            field,
            dealii::DataComponentInterpretation::component_is_part_of_vector);
          for (unsigned int c = 0; c < 3; ++c)
            collection.names.push_back(field);
        }
      for (const auto &[field, values] : scalars)
        collection.names.push_back(field);

      constexpr unsigned int n_vertices = 1 << patch_dim;
      collection.patches.resize(items.size());
      for (unsigned int i = 0; i < items.size(); ++i)
        {
          auto &patch = collection.patches[i];
          // deal.II 9.4's Patch() leaves the reference cell invalid, and the
          // VTU writer then writes empty offsets and types arrays (a file
          // that VTK readers cannot read); points have a fixed one.
          if constexpr (patch_dim > 0)
            patch.reference_cell =
              dealii::ReferenceCells::get_hypercube<patch_dim>();
          for (unsigned int v = 0; v < n_vertices; ++v)
            patch.vertices[v] = items[i][v];
          patch.patch_index = i;
          patch.data.reinit(n_components, n_vertices);
          for (unsigned int v = 0; v < n_vertices; ++v)
            {
              unsigned int k = 0;
              for (const auto &field : vectors)
                for (unsigned int c = 0; c < 3; ++c)
                  patch.data(k++, v) = field.second[i][c];
              for (const auto &field : scalars)
                patch.data(k++, v) = field.second[i];
            }
        }

      // Fast compression: the output of large runs is written at every
      // Output interval, and best_compression costs several times more
      // time for a few percent smaller files.
      dealii::DataOutBase::VtkFlags flags;
      flags.compression_level =
        dealii::DataOutBase::VtkFlags::ZlibCompressionLevel::best_speed;
      collection.set_flags(flags);
      // One piece per rank, NAME_COUNTER.RANK.vtu as
      // DataOutInterface::write_vtu_with_pvtu_record() names them, but only
      // the ranks that hold patches write one and the record lists only
      // those: deal.II writes an empty piece without its Points element,
      // which VTK readers (ParaView) report as an error. Rank 0 writes its
      // piece even when empty if no rank holds patches, so that every
      // record has a piece.
      const unsigned int n_ranks =
        dealii::Utilities::MPI::n_mpi_processes(comm);
      const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(comm);
      const std::string  base =
        name + "_" +
        dealii::Utilities::int_to_string(times_and_names.size(), 4);
      const auto piece = [&](const unsigned int r) {
        return base + "." +
               dealii::Utilities::int_to_string(
                 r, dealii::Utilities::needed_digits(n_ranks - 1)) +
               ".vtu";
      };
      const std::vector<unsigned int> has_patches =
        dealii::Utilities::MPI::all_gather(
          comm, static_cast<unsigned int>(!collection.patches.empty()));
      std::vector<std::string> pieces;
      for (unsigned int r = 0; r < n_ranks; ++r)
        if (has_patches[r])
          pieces.push_back(piece(r));
      const bool none = pieces.empty();
      if (none)
        pieces.push_back(piece(0));
      if (has_patches[rank] || (none && rank == 0))
        {
          std::ofstream vtu(directory + "/" + piece(rank));
          collection.write_vtu(vtu);
        }
      const std::string record = base + ".pvtu";
      if (rank == 0)
        {
          std::ofstream pvtu(directory + "/" + record);
          collection.write_pvtu_record(pvtu, pieces);
        }
      times_and_names.emplace_back(time, record);
      if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
        {
          std::ofstream pvd(directory + "/" + name + ".pvd");
          dealii::DataOutBase::write_pvd_record(pvd, times_and_names);
        }
    }



    template class PatchSeries<0>;
    template class PatchSeries<2>;
  } // namespace Postprocess
} // namespace meshfrac
