#include <algorithm>
#include <boost/iterator/function_output_iterator.hpp>
#include <meshfrac/efg/box_around.h>
#include <meshfrac/efg/neighbour_search.h>

namespace meshfrac
{
  namespace EFG
  {
    using namespace dealii;
    namespace bgi = boost::geometry::index;

    namespace
    {
      template <int dim>
      RTree<std::pair<BoundingBox<dim>, unsigned int>>
      pack_supports(const ParticleSet<dim> &particles, const double scale)
      {
        std::vector<std::pair<BoundingBox<dim>, unsigned int>> boxes;
        boxes.reserve(particles.n_local());
        for (unsigned int i = 0; i < particles.n_local(); ++i)
          {
            boxes.emplace_back(box_around(particles.position(i),
                                          scale * particles.support_radius(i),
                                          particles.support_stretch(i)),
                               i);
          }
        return pack_rtree(boxes);
      }
    } // namespace



    template <int dim>
    NeighbourSearch<dim>::NeighbourSearch(const ParticleSet<dim> &particles,
                                          const double fallback_factor)
      : particles(particles)
      , fallback_factor(fallback_factor)
      , regular(pack_supports(particles, 1.))
      , large(pack_supports(particles, fallback_factor))
    {
    }



    template <int dim>
    void
    NeighbourSearch<dim>::find(const Point<dim>          &x,
                               const bool                 enlarged,
                               std::vector<unsigned int> &result) const
    {
      result.clear();
      const double scale = enlarged ? fallback_factor : 1.;
      const auto   keep =
        [&](const std::pair<BoundingBox<dim>, unsigned int> &leaf) {
          const unsigned int i = leaf.second;
          const double       r = scale * particles.support_radius(i);
          if (particles.support_offset(i, x).norm_square() < r * r)
            result.push_back(i);
        };
      (enlarged ? large : regular)
        .query(bgi::intersects(x), boost::make_function_output_iterator(keep));
      std::sort(result.begin(), result.end());
    }



    template class NeighbourSearch<3>;
  } // namespace EFG
} // namespace meshfrac
