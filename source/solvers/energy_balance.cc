#include <algorithm>
#include <cmath>
#include <meshfrac/solvers/energy_balance.h>

namespace meshfrac
{
  namespace Solvers
  {
    double
    EnergyBalance::relative_error() const
    {
      const double scale =
        std::max({std::abs(kinetic), std::abs(internal), std::abs(external)});
      return scale > 0 ? std::abs(kinetic + internal - external) / scale : 0.;
    }
  } // namespace Solvers
} // namespace meshfrac
