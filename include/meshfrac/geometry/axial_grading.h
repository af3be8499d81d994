#ifndef meshfrac_geometry_axial_grading_h
#define meshfrac_geometry_axial_grading_h

#include <vector>

namespace meshfrac
{
  namespace Geometry
  {
    /**
     * Cell lengths for a segment of length @p length that is fine at its
     * start: cells of size @p fine over the first @p fine_length, then each
     * cell @p ratio times longer than the previous one until @p coarse is
     * reached, then cells of size @p coarse. The lengths are scaled by one
     * common factor so that they add up to @p length exactly; there is at
     * least one cell.
     */
    std::vector<double>
    graded_cell_lengths(double length,
                        double fine,
                        double coarse,
                        double ratio,
                        double fine_length);

    /**
     * The cumulative, normalised positions (the last one is 1) of the cell
     * boundaries for cells of the given lengths, as gmsh's extrusion wants
     * them. With @p reverse the cells are taken in reverse order.
     */
    std::vector<double>
    normalised_layer_heights(const std::vector<double> &cell_lengths,
                             bool                       reverse);
  } // namespace Geometry
} // namespace meshfrac

#endif
