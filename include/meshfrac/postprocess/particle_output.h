#ifndef meshfrac_postprocess_particle_output_h
#define meshfrac_postprocess_particle_output_h

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <string>
#include <utility>
#include <vector>

namespace meshfrac
{
  namespace Postprocess
  {
    /**
     * The solution of a meshfree run as a time series of point clouds: one
     * VTK vertex per locally owned particle at its reference position, with
     * named scalar and 3-vector fields, written as NAME_NNNN.R.vtu per rank
     * with a NAME_NNNN.pvtu record and a NAME.pvd collection of all times.
     * A vector field named "displacement" lets ParaView's "Warp by vector"
     * show the deformed shape. Collective.
     */
    class ParticleOutput
    {
    public:
      /// Files go to @p directory with base name @p name (e.g. solution).
      ParticleOutput(const std::string &directory,
                     const std::string &name,
                     const MPI_Comm    &comm);

      /**
       * Write the state at @p time. @p positions: the locally owned
       * particles; @p vectors: (name, one 3-vector per particle);
       * @p scalars: (name, one value per particle).
       */
      void
      write(
        double                               time,
        const std::vector<dealii::Point<3>> &positions,
        const std::vector<
          std::pair<std::string, std::vector<dealii::Tensor<1, 3>>>> &vectors,
        const std::vector<std::pair<std::string, std::vector<double>>>
          &scalars);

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
