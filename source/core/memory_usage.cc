#include <deal.II/base/utilities.h>
#include <meshfrac/core/memory_usage.h>

namespace meshfrac
{
  double
  resident_memory()
  {
    dealii::Utilities::System::MemoryStats stats;
    dealii::Utilities::System::get_memory_stats(stats);
    return 1024. * stats.VmRSS;
  }



  double
  peak_resident_memory()
  {
    dealii::Utilities::System::MemoryStats stats;
    dealii::Utilities::System::get_memory_stats(stats);
    return 1024. * stats.VmHWM;
  }
} // namespace meshfrac
