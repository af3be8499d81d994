#ifndef meshfrac_time_integration_checkpoint_h
#define meshfrac_time_integration_checkpoint_h

#include <deal.II/base/mpi.h>
#include <functional>
#include <meshfrac/core/archive.h>
#include <string>

namespace meshfrac
{
  namespace TimeIntegration
  {
    /**
     * The checkpoints of a run in its output directory (doc/architecture.md,
     * "Checkpoint and restart"): OUTPUT_DIR/checkpoint-SSSSSSSSS (S the
     * step) holds a header (format, number of ranks, time, step, a hash of
     * the run's parameters.prm), one state file per rank (rank-R.bin, an
     * Archive) and whatever files the solver adds (the triangulation). A
     * checkpoint is written under checkpoint.tmp and renamed when complete,
     * so that a run stopped while writing leaves the previous one intact;
     * the last two are kept.
     */
    class Checkpoints
    {
    public:
      /// The checkpoints of the run whose output directory is @p directory.
      Checkpoints(const std::string &directory, MPI_Comm comm);

      /**
       * Write a checkpoint of step @p step at time @p time: @p serialize
       * passes every rank's state to an archive, @p add_files writes further
       * files into the directory it is given (may be empty). Returns the
       * checkpoint's directory. Collective.
       */
      std::string
      write(double                                          time,
            unsigned int                                    step,
            const std::function<void(Archive &)>           &serialize,
            const std::function<void(const std::string &)> &add_files) const;

      /**
       * The newest complete checkpoint in the output directory, checked
       * against this run: an InputError (one line) if there is none, or if
       * it was written by another format, another number of ranks or
       * another parameters.prm than the one in the directory now. Collective.
       */
      std::string
      newest() const;

      /// The simulated time [s] at which checkpoint @p path was written.
      /// Collective.
      double
      time_of(const std::string &path) const;

      /// Load the state of checkpoint @p path into @p serialize. Collective.
      void
      read(const std::string                    &path,
           const std::function<void(Archive &)> &serialize) const;

    private:
      const std::string directory;
      const MPI_Comm    comm;
    };
  } // namespace TimeIntegration
} // namespace meshfrac

#endif
