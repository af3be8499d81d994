#include <meshfrac/core/input_error.h>
#include <meshfrac/core/mpi_tools.h>
#include <stdexcept>
#include <string>

namespace meshfrac
{
  void
  run_on_root(const MPI_Comm &comm, const std::function<void()> &task)
  {
    // 0 = fine, 1 = input error, 2 = any other error.
    int         status = 0;
    std::string message;
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
      {
        try
          {
            task();
          }
        catch (const InputError &e)
          {
            status  = 1;
            message = e.what();
          }
        catch (const std::exception &e)
          {
            status  = 2;
            message = e.what();
          }
      }
    status  = dealii::Utilities::MPI::broadcast(comm, status, 0);
    message = dealii::Utilities::MPI::broadcast(comm, message, 0);
    if (status == 1)
      throw InputError(message);
    if (status == 2)
      throw std::runtime_error(message);
  }
} // namespace meshfrac
