#ifndef meshfrac_efg_conditioning_report_h
#define meshfrac_efg_conditioning_report_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <limits>
#include <ostream>
#include <vector>

namespace meshfrac
{
  namespace EFG
  {
    /**
     * The conditioning diagnostic of a ShapeTable: how many evaluation
     * points needed which fallback (see MLSStatus), the smallest reciprocal
     * condition number of an accepted moment matrix, and the positions of
     * the first flagged points.
     */
    template <int dim>
    struct ConditioningReport
    {
      /// Number of evaluation points.
      unsigned long long n_points   = 0;
      /// Points with linear MLS on enlarged supports (MLSStatus::enlarged).
      unsigned long long n_enlarged = 0;
      /// Points with Shepard functions (MLSStatus::shepard).
      unsigned long long n_shepard  = 0;
      /// Points dropped because no particle sees them (MLSStatus::removed).
      unsigned long long n_removed  = 0;
      /// Smallest reciprocal condition number of an accepted (regular or
      /// enlarged) moment matrix; infinity if there is none.
      double             min_rcond  = std::numeric_limits<double>::infinity();
      /// Up to max_examples flagged points.
      std::vector<dealii::Point<dim>> examples;

      /// The number of flagged points kept in examples.
      static constexpr unsigned int max_examples = 5;

      /// True if any point needed a fallback.
      bool
      any_flagged() const
      {
        return n_enlarged + n_shepard + n_removed > 0;
      }

      /// The report summed over all ranks of @p comm. Collective.
      ConditioningReport
      reduce(const MPI_Comm &comm) const;

      /// Print the diagnostic (one line, plus one line per example).
      void
      print(std::ostream &out) const;
    };
  } // namespace EFG
} // namespace meshfrac

#endif
