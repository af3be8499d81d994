#include <meshfrac/postprocess/crack_output.h>

namespace meshfrac
{
  namespace Postprocess
  {
    CrackOutput::CrackOutput(const std::string &directory, const MPI_Comm &comm)
      : series(directory, "crack", comm)
    {
    }



    void
    CrackOutput::write(const double                             time,
                       const std::vector<Fracture::CrackFacet> &facets,
                       const std::vector<dealii::Tensor<1, 3>> &displacements)
    {
      static_assert(Fracture::CrackFacet::n_vertices == 8,
                    "the octagon is split into three quadrilaterals");
      // Corners c0..c7 counter-clockwise: quadrilaterals (c0 c1 c2 c3),
      // (c0 c3 c4 c7), (c4 c5 c6 c7), in lexicographic vertex order.
      constexpr unsigned int            quads[3][4] = {{0, 1, 3, 2},
                                                       {0, 3, 7, 4},
                                                       {4, 5, 7, 6}};
      std::vector<PatchSeries<2>::Item> items;
      std::vector<dealii::Tensor<1, 3>> u, normal;
      std::vector<double>               formed;
      for (unsigned int f = 0; f < facets.size(); ++f)
        {
          const auto corners = facets[f].vertices();
          for (const auto &quad : quads)
            {
              PatchSeries<2>::Item item;
              for (unsigned int v = 0; v < 4; ++v)
                item[v] = corners[quad[v]];
              items.push_back(item);
              u.push_back(displacements[f]);
              normal.push_back(facets[f].normal);
              formed.push_back(facets[f].time);
            }
        }
      series.write(time,
                   items,
                   {{"displacement", u}, {"normal", normal}},
                   {{"time_formed", formed}});
    }
  } // namespace Postprocess
} // namespace meshfrac
