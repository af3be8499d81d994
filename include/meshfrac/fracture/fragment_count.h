#ifndef meshfrac_fracture_fragment_count_h
#define meshfrac_fracture_fragment_count_h

#include <meshfrac/fracture/bond_network.h>
#include <vector>

namespace meshfrac
{
  namespace Fracture
  {
    /**
     * The number of fragments: connected pieces of the graph of intact bonds
     * whose mass is at least @p min_mass_fraction of the total mass
     * (@p masses: one per locally owned particle). Every particle is labelled
     * with the smallest global index of its piece: union-find over the bonds
     * of this rank, then the labels of ghost particles go to their owners
     * (minimum) and back, until no label changes on any rank. The count is
     * independent of the partition. The pairs @p holding (an owned and a
     * local particle: broken bonds whose cohesive force still holds them
     * together) join pieces as intact bonds do. Collective.
     */
    unsigned int
    count_fragments(
      const BondNetwork         &bonds,
      const std::vector<double> &masses,
      double                     min_mass_fraction,
      const std::vector<std::pair<unsigned int, unsigned int>> &holding = {});
  } // namespace Fracture
} // namespace meshfrac

#endif
