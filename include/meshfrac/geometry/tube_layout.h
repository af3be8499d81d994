#ifndef meshfrac_geometry_tube_layout_h
#define meshfrac_geometry_tube_layout_h

#include <array>
#include <meshfrac/geometry/geometry_parameters.h>
#include <string>
#include <vector>

namespace meshfrac
{
  namespace Geometry
  {
    /**
     * A gmsh session (initialize, quiet terminal, one model) that is closed
     * when the object goes out of scope, also on errors.
     */
    class GmshSession
    {
    public:
      /// Initialize gmsh (terminal output off) and add the model
      /// @p model_name.
      explicit GmshSession(const std::string &model_name);
      /// Finalize gmsh.
      ~GmshSession();
      GmshSession(const GmshSession &) = delete;
      GmshSession &
      operator=(const GmshSession &) = delete;
    };

    /**
     * The cell counts of the tube's cross-section that GeometryParameters
     * imply: radial bands (with a notch: ligament and notch depth) and three
     * sectors (the slot sector between the planes z = +-width/2, and the two
     * halves of the rest of the annulus).
     */
    struct CrossSectionLayout
    {
      /// Radii of the band boundaries, inside out.
      std::vector<double> radii;
      /// Cells through each band.
      std::vector<int> band_cells;
      /// Width of the slot sector (the real slot, or one cell without notch).
      double slot_sector_width;
      /// Cells across the slot sector.
      int    slot_sector_cells;
      /// Cells along each half of the rest of the circumference.
      int half_cells;
      /// Index of the band that the notch cuts away (or -1).
      int notch_band;
    };

    /// The layout of the cross-section of @p geometry.
    CrossSectionLayout
    cross_section_layout(const GeometryParameters &geometry);

    /**
     * Where GeometryParameters::SlotSector::notch_only moves the vertex at
     * @p x of the solid mesh: at the axial distance d beyond the notch's
     * ends the slot sector's half-width goes from w/2 (d = 0) linearly to
     * W/2 = Cells across notch x Cell size / 2 (d >= 2 Cell size); a
     * vertex at angle theta from the notch line on its circle of radius r
     * moves on that circle, in the sector by the ratio of the sector's
     * half-angles asin(W_d / 2r) / asin(w / 2r), beside it so that the rest
     * of the circle is divided in the same proportions. The flank planes
     * z = +-w/2 go to the planes z = +-W_d/2. Identity along the notch,
     * without a notch or
     * where W <= w.
     */
    std::array<double, 3>
    widened_slot_sector(const GeometryParameters   &geometry,
                        const std::array<double, 3> &x);

    /**
     * The layout of the shell's mid-surface circle: cross_section_layout()
     * with the slot sector of GeometryParameters::shell_strip_width() (one
     * cell across it for ShellNotchStrip::one_cell).
     */
    CrossSectionLayout
    mid_surface_layout(const GeometryParameters &geometry);

    /**
     * One axial segment of the extrusion: its length and the normalised
     * cumulative positions of its cell boundaries.
     */
    struct AxialSegment
    {
      /// Axial length of the segment [m].
      double              length;
      /// Cumulative positions of its cell boundaries over its length, in
      /// (0, 1] (the gmsh extrusion heights; the last is 1).
      std::vector<double> heights;
    };

    /**
     * The axial segments [0, a], [a, b], [b, L] with a, b the notch ends,
     * graded away from the notch (without a notch: [0, L/2], [L/2, L],
     * graded away from the centre).
     */
    std::vector<AxialSegment>
    axial_segments(const GeometryParameters &geometry);

    /**
     * The gmsh (built-in kernel) entities of one circle of the cross-section
     * at x = 0: the points on the flank planes z = +-w/2 and at angle pi, and
     * the three transfinite arcs between them.
     */
    struct TubeCircle
    {
      /** @var minus
       * The point at z = -w/2. */
      /** @var pi
       * The point at angle pi (y = -radius, z = 0). */
      /// The point at z = +w/2 (y > 0).
      int plus, minus, pi;
      /** @var upper
       * The arc from plus to pi (z > 0). */
      /** @var lower
       * The arc from pi to minus (z < 0). */
      /// The arc of the slot sector, from minus to plus.
      int slot, upper, lower;
    };

    /**
     * Add the circle of @p radius about the point @p centre to the current
     * gmsh model, with the node counts of @p layout on its arcs.
     */
    TubeCircle
    add_tube_circle(int                       centre,
                    double                    radius,
                    const CrossSectionLayout &layout);

    /**
     * Extrude the cross-section entities @p section (of dimension 1 or 2,
     * each with 2 resp. 4 boundary entities) along x through @p segments,
     * one after the other, with recombined structured layers. Returns, per
     * segment, the extruded entities (dimension + 1) in the order of
     * @p section; on return @p section holds the tops of the last segment.
     */
    std::vector<std::vector<int>>
    extrude_through_segments(int                              dim,
                             std::vector<int>                &section,
                             const std::vector<AxialSegment> &segments);
  } // namespace Geometry
} // namespace meshfrac

#endif
