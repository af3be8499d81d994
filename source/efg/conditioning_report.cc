#include <meshfrac/efg/conditioning_report.h>

namespace meshfrac
{
  namespace EFG
  {
    using namespace dealii;

    template <int dim>
    ConditioningReport<dim>
    ConditioningReport<dim>::reduce(const MPI_Comm &comm) const
    {
      ConditioningReport<dim> sum;
      sum.n_points   = Utilities::MPI::sum(n_points, comm);
      sum.n_enlarged = Utilities::MPI::sum(n_enlarged, comm);
      sum.n_shepard  = Utilities::MPI::sum(n_shepard, comm);
      sum.n_removed  = Utilities::MPI::sum(n_removed, comm);
      sum.min_rcond  = Utilities::MPI::min(min_rcond, comm);
      for (const auto &rank_examples :
           Utilities::MPI::all_gather(comm, examples))
        for (const auto &p : rank_examples)
          if (sum.examples.size() < max_examples)
            sum.examples.push_back(p);
      return sum;
    }



    template <int dim>
    void
    ConditioningReport<dim>::print(std::ostream &out) const
    {
      out << "EFG conditioning: " << n_points << " points, smallest accepted "
          << "reciprocal condition number " << min_rcond;
      if (!any_flagged())
        {
          out << ", no fallback needed\n";
          return;
        }
      out << "; ill-conditioned points: " << n_enlarged
          << " with enlarged supports, " << n_shepard
          << " with Shepard functions, " << n_removed
          << " dropped (no particle in reach)\n";
      for (const auto &p : examples)
        out << "  ill-conditioned point at (" << p << ")\n";
    }



    template struct ConditioningReport<3>;
  } // namespace EFG
} // namespace meshfrac
