#ifndef meshfrac_core_mpi_tools_h
#define meshfrac_core_mpi_tools_h

#include <deal.II/base/mpi.h>
#include <functional>

namespace meshfrac
{
  /**
   * Run @p task on rank 0 of @p comm only (file system work, gmsh) and make
   * every rank fail alike if it fails: an exception thrown on rank 0 is
   * rethrown on all ranks as std::runtime_error (InputError stays
   * InputError) with the same message. Collective.
   */
  void
  run_on_root(const MPI_Comm &comm, const std::function<void()> &task);
} // namespace meshfrac

#endif
