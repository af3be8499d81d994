#ifndef meshfrac_geometry_geometry_parameters_h
#define meshfrac_geometry_geometry_parameters_h

#include <algorithm>
#include <deal.II/base/parameter_handler.h>

namespace meshfrac
{
  namespace Geometry
  {
    /**
     * The notched tube (subsection Geometry) and how it is meshed (subsection
     * Geometry/Mesh). The tube axis is x, the ignition end is x = 0, the
     * notch is an external axial slot centred at angle 0 (the +y direction;
     * y = r cos(theta), z = r sin(theta)).
     */
    struct GeometryParameters
    {
      /// How the Mindlin shell's mid-surface mesh represents the notch.
      enum class ShellNotchStrip
      {
        /// A strip as wide as the slot, of the ligament's thickness.
        slot,
        /// One element of Cell size across, of the thickness that keeps the
        /// hoop compliance of the slot and the wall beside it.
        one_cell
      };

      /// Where the solid mesh's slot sector (the cells between the notch's
      /// flank planes) is as narrow as the slot.
      enum class SlotSector
      {
        /// Along the whole tube: the extrusion of the notch's section.
        whole_tube,
        /// Along the notch only: beyond its ends the sector widens to
        /// Cells across notch x Cell size.
        notch_only
      };

      /// Outer diameter of the tube [m].
      double outer_diameter       = 0.0413;
      /// Wall thickness of the tube [m].
      double wall_thickness       = 0.00089;
      /// Length of the tube [m]; it runs from x = 0 (the ignition end) to x =
      /// tube_length.
      double tube_length          = 0.914;
      /// Axial length of the external notch [m]; 0: no notch.
      double notch_length         = 0.0254;
      /// Depth of the notch below the outer surface [m].
      double notch_depth          = 0.00056;
      /// Width of the slot [m]: its flanks are the planes z = +-width/2.
      double notch_width          = 0.0003;
      /// Axial position of the notch centre [m], measured from x = 0.
      double notch_axial_position = 0.457;

      /// Number of hexahedral cell layers through the wall.
      unsigned int cells_through_thickness = 2;
      /// Number of cells across the width of the slot (and of the ligament
      /// below it).
      unsigned int cells_across_notch      = 1;
      /// Target cell size [m] around the circumference everywhere and axially
      /// along the notch and the refined zone.
      double       cell_size               = 1e-3;
      /// Axial cell size far from the notch [m]; 0: uniform (cell_size).
      double       far_field_cell_size     = 4e-3;
      /// Ratio of the lengths of axially neighbouring cells in the graded zone
      /// (>= 1).
      double       grading_ratio           = 1.15;
      /// Axial length [m] on each side of the notch (or of the tube centre
      /// without a notch) that keeps cell_size before the grading starts.
      double       refined_zone_length     = 0.03;
      /// Times the background cells near the notch are halved (deal.II
      /// refinement after reading the gmsh mesh).
      unsigned int notch_refinement_levels = 0;
      /// Reach of that refinement beyond the slot [m].
      double notch_refinement_margin = 2e-3;
      /// The notch strip of the shell's mid-surface mesh.
      ShellNotchStrip shell_notch_strip = ShellNotchStrip::slot;
      /// Where the solid mesh's slot sector is as narrow as the slot.
      SlotSector slot_sector = SlotSector::notch_only;

      /// Declare subsection Geometry (with subsection Mesh) in @p prm.
      static void
      declare(dealii::ParameterHandler &prm);

      /// Read the values from @p prm and validate them (throws InputError).
      void
      parse(dealii::ParameterHandler &prm);

      /**
       * Throw an InputError naming the entry if the geometry is impossible:
       * non-positive sizes, a notch as deep as the wall or longer than the
       * tube, a notch that leaves the tube, a grading that coarsens.
       */
      void
      validate() const;

      /**
       * The width of the shell's notch strip [m]: Notch width, or Cell size
       * for ShellNotchStrip::one_cell where the cell is wider than the
       * slot.
       */
      double
      shell_strip_width() const
      {
        return shell_notch_strip == ShellNotchStrip::one_cell ?
                 std::max(notch_width, cell_size) :
                 notch_width;
      }

      /**
       * The thickness of the shell's notch strip [m]: over its width w_s
       * the hoop compliance of the slot (width w, the ligament t_l = Wall
       * thickness - Notch depth) in series with the wall t beside it,
       * w_s / t_s = w / t_l + (w_s - w) / t (doc/shell.md "The notch
       * strip"); t_l for ShellNotchStrip::slot.
       */
      double
      shell_strip_thickness() const
      {
        const double w_s = shell_strip_width(), t = wall_thickness,
                     t_l = t - notch_depth;
        return w_s == notch_width ?
                 t_l :
                 w_s / (notch_width / t_l + (w_s - notch_width) / t);
      }

      /// Outer radius of the tube [m].
      double
      outer_radius() const
      {
        return 0.5 * outer_diameter;
      }

      /// Inner radius of the tube [m].
      double
      inner_radius() const
      {
        return outer_radius() - wall_thickness;
      }

      /// Radius of the notch bottom.
      double
      notch_bottom_radius() const
      {
        return outer_radius() - notch_depth;
      }

      /// Does the tube have a notch (notch_length > 0)?
      bool
      has_notch() const
      {
        return notch_length > 0;
      }

      /// Axial position of the notch's end nearer the ignition end [m].
      double
      notch_start() const
      {
        return notch_axial_position - 0.5 * notch_length;
      }

      /// Axial position of the notch's end farther from the ignition end [m].
      double
      notch_end() const
      {
        return notch_axial_position + 0.5 * notch_length;
      }

      /// The axial cell size far from the notch (Cell size if not graded).
      double
      coarse_cell_size() const
      {
        return far_field_cell_size > 0 ? far_field_cell_size : cell_size;
      }
    };
  } // namespace Geometry
} // namespace meshfrac

#endif
