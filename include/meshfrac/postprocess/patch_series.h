#ifndef meshfrac_postprocess_patch_series_h
#define meshfrac_postprocess_patch_series_h

#include <array>
#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <meshfrac/core/archive.h>
#include <string>
#include <utility>
#include <vector>

namespace meshfrac
{
  namespace Postprocess
  {
    /**
     * A time series of VTK pieces made of simple items - vertices
     * (patch_dim 0) or quadrilaterals (patch_dim 2) - each carrying constant
     * named fields: NAME_NNNN.R.vtu per rank, a NAME_NNNN.pvtu record and a
     * NAME.pvd collection of all times. Collective.
     */
    template <int patch_dim>
    class PatchSeries
    {
    public:
      /// The corners of one item, in deal.II's lexicographic order.
      using Item = std::array<dealii::Point<3>, (1 << patch_dim)>;
      /// (name, one 3-vector per item).
      using VectorFields =
        std::vector<std::pair<std::string, std::vector<dealii::Tensor<1, 3>>>>;
      /// (name, one value per item).
      using ScalarFields =
        std::vector<std::pair<std::string, std::vector<double>>>;

      /// Files go to @p directory with base name @p name.
      PatchSeries(const std::string &directory,
                  const std::string &name,
                  const MPI_Comm    &comm);

      /// Write this rank's @p items with their fields at @p time.
      void
      write(double                   time,
            const std::vector<Item> &items,
            const VectorFields      &vectors,
            const ScalarFields      &scalars);

      /// Write or read the times and files written so far (a checkpoint:
      /// a resumed run numbers its files on and rewrites NAME.pvd with
      /// them).
      void
      serialize(Archive &archive)
      {
        archive.section("PatchSeries " + name);
        archive &times_and_names;
      }

      /// Number of outputs written.
      unsigned int
      n_outputs() const
      {
        return times_and_names.size();
      }

    private:
      const std::string                           directory;
      const std::string                           name;
      const MPI_Comm                              comm;
      std::vector<std::pair<double, std::string>> times_and_names;
    };
  } // namespace Postprocess
} // namespace meshfrac

#endif
