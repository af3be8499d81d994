#include <algorithm>
#include <meshfrac/fracture/cohesive_bonds.h>

namespace meshfrac
{
  namespace Fracture
  {
    using namespace dealii;

    CohesiveBonds::CohesiveBonds(const double critical_stress,
                                 const double fracture_energy)
      : sigma_c(critical_stress)
      , fracture_energy(fracture_energy)
      , delta_c(2 * fracture_energy / critical_stress)
    {
    }



    void
    CohesiveBonds::add(const std::vector<BondNetwork::BrokenBond> &broken,
                       const std::vector<Share>                   &shares,
                       const Positions                            &positions)
    {
      for (unsigned int k = 0; k < broken.size(); ++k)
        bonds.push_back(
          {broken[k].owned,
           broken[k].partner,
           broken[k].counted,
           shares[k].area,
           std::max(shares[k].cosine, min_cosine),
           positions(broken[k].owned).distance(positions(broken[k].partner)),
           0.});
    }



    void
    CohesiveBonds::add_forces(const Positions           &positions,
                              std::vector<Tensor<1, 3>> &force)
    {
      for (Bond &bond : bonds)
        {
          const Tensor<1, 3> d =
            positions(bond.partner) - positions(bond.owned);
          const double length  = d.norm();
          const double opening = (length - bond.length) / bond.cosine;
          bond.max_opening     = std::max(bond.max_opening, opening);
          // Spent now: the full a c G_c dissipated (the bond is dropped
          // below).
          if (bond.max_opening >= delta_c)
            {
              if (bond.counted)
                spent_energy += bond.area * bond.cosine * fracture_energy;
              continue;
            }
          if (opening <= 0)
            continue;
          const double traction = this->traction(opening, bond.max_opening);
          // The force on the owned end pulls it towards the partner; as an
          // internal force (M a = f_ext - f_int) it enters with a minus.
          force[bond.owned] -= (bond.area * traction / length) * d;
        }
      // Stable removal keeps every particle's bonds in the same order on any
      // number of ranks.
      bonds.erase(std::remove_if(bonds.begin(),
                                 bonds.end(),
                                 [&](const Bond &bond) {
                                   return bond.max_opening >= delta_c;
                                 }),
                  bonds.end());
    }



    double
    CohesiveBonds::dissipated_energy(const MPI_Comm comm) const
    {
      // Linear softening, unloading towards the origin: a bond opened to
      // delta_max (stretched to c delta_max) has dissipated
      // a c sigma_c delta_max / 2.
      double local = spent_energy;
      for (const Bond &bond : bonds)
        if (bond.counted)
          local += 0.5 * bond.area * bond.cosine * sigma_c * bond.max_opening;
      return Utilities::MPI::sum(local, comm);
    }



    double
    CohesiveBonds::stored_energy(const Positions &positions,
                                 const MPI_Comm   comm) const
    {
      double local = 0;
      for (const Bond &bond : bonds)
        if (bond.counted)
          {
            // The opening of the last add_forces(): at most max_opening.
            const double opening = std::min(
              (positions(bond.partner).distance(positions(bond.owned)) -
               bond.length) /
                bond.cosine,
              bond.max_opening);
            if (opening > 0 && bond.max_opening < delta_c)
              local += 0.5 * bond.area * bond.cosine *
                       traction(opening, bond.max_opening) * opening;
          }
      return Utilities::MPI::sum(local, comm);
    }



    double
    CohesiveBonds::traction(const double opening,
                            const double max_opening) const
    {
      return sigma_c * (1 - max_opening / delta_c) *
             std::min(opening / max_opening, 1.);
    }



    std::vector<std::pair<unsigned int, unsigned int>>
    CohesiveBonds::holding_pairs() const
    {
      std::vector<std::pair<unsigned int, unsigned int>> pairs;
      for (const Bond &bond : bonds)
        pairs.emplace_back(bond.owned, bond.partner);
      return pairs;
    }



    std::uint64_t
    CohesiveBonds::n_bonds(const MPI_Comm comm) const
    {
      const std::uint64_t local =
        std::count_if(bonds.begin(), bonds.end(), [](const Bond &bond) {
          return bond.counted;
        });
      return Utilities::MPI::sum(local, comm);
    }



    void
    CohesiveBonds::serialize(Archive &archive)
    {
      archive.section("CohesiveBonds");
      archive &bonds &spent_energy;
    }
  } // namespace Fracture
} // namespace meshfrac
