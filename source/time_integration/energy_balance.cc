#include <algorithm>
#include <cmath>
#include <meshfrac/time_integration/energy_balance.h>

namespace meshfrac
{
  namespace TimeIntegration
  {
    StateEnergy
    sum(const StateEnergy &local, const MPI_Comm comm)
    {
      const double parts[2] = {local.stored, local.separation};
      double       total[2];
      dealii::Utilities::MPI::sum(dealii::ArrayView<const double>(parts, 2),
                                  comm,
                                  dealii::ArrayView<double>(total, 2));
      return {total[0], total[1]};
    }



    void
    EnergyBalance::update_peak()
    {
      peak = std::max(
        {peak, std::abs(kinetic), std::abs(internal), std::abs(external)});
    }



    double
    EnergyBalance::relative_error() const
    {
      return peak > 0 ? std::abs(kinetic + internal - external) / peak : 0.;
    }



    double
    EnergyBalance::relative_stored_energy() const
    {
      return peak > 0 ? (internal - plastic) / peak : 0.;
    }



    double
    EnergyBalance::relative_account_error() const
    {
      return peak > 0 ? std::abs(kinetic + state.stored + plastic +
                                 state.separation - external) /
                          peak :
                        0.;
    }
  } // namespace TimeIntegration
} // namespace meshfrac
