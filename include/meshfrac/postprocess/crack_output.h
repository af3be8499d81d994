#ifndef meshfrac_postprocess_crack_output_h
#define meshfrac_postprocess_crack_output_h

#include <meshfrac/fracture/crack_facet.h>
#include <meshfrac/postprocess/patch_series.h>

namespace meshfrac
{
  namespace Postprocess
  {
    /**
     * The crack surface as a time series crack.pvd: every crack facet as a
     * polygon (three quadrilaterals) at its reference position, with the
     * displacement of its failed point (so that "Warp by vector" puts it
     * into the deformed tube), its normal and the time it formed.
     * Collective.
     */
    class CrackOutput
    {
    public:
      /// Files go to @p directory as crack.pvd and crack_NNNN.*.
      CrackOutput(const std::string &directory, const MPI_Comm &comm);

      /// Write this rank's @p facets with the @p displacements of their
      /// failed points at @p time.
      void
      write(double                                   time,
            const std::vector<Fracture::CrackFacet> &facets,
            const std::vector<dealii::Tensor<1, 3>> &displacements);

      /// Write or read the outputs written so far (a checkpoint).
      void
      serialize(Archive &archive)
      {
        archive &series;
      }

    private:
      PatchSeries<2> series;
    };
  } // namespace Postprocess
} // namespace meshfrac

#endif
