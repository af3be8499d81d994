#ifndef meshfrac_core_memory_usage_h
#define meshfrac_core_memory_usage_h

namespace meshfrac
{
  /**
   * The resident memory of this process now (VmRSS of /proc/self/status,
   * through dealii::Utilities::System::get_memory_stats()) [bytes]; 0 where
   * the system does not report it.
   */
  double
  resident_memory();

  /**
   * The peak resident memory of this process so far (VmHWM) [bytes]; 0
   * where the system does not report it.
   */
  double
  peak_resident_memory();
} // namespace meshfrac

#endif
