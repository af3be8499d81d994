#include <algorithm>
#include <cmath>
#include <meshfrac/core/choice.h>
#include <meshfrac/core/input_error.h>
#include <meshfrac/core/parameter_file.h>
#include <meshfrac/geometry/geometry_parameters.h>


namespace meshfrac
{
  namespace Geometry
  {
    namespace
    {
      const ChoiceNames<GeometryParameters::ShellNotchStrip> strip_names{
        {"slot", GeometryParameters::ShellNotchStrip::slot},
        {"one cell", GeometryParameters::ShellNotchStrip::one_cell}};
      const ChoiceNames<GeometryParameters::SlotSector> sector_names{
        {"whole tube", GeometryParameters::SlotSector::whole_tube},
        {"notch only", GeometryParameters::SlotSector::notch_only}};

      std::string
      show(const std::string &entry, const double value)
      {
        return describe_entry("Geometry/" + entry, value);
      }

      void
      require_positive(const std::string &entry, const double value)
      {
        require_input(value > 0, show(entry, value) + " must be positive");
      }
    } // namespace



    void
    GeometryParameters::declare(dealii::ParameterHandler &prm)
    {
      using dealii::Patterns::Double;
      using dealii::Patterns::Integer;
      prm.enter_subsection("Geometry");
      {
        prm.declare_entry(
          "Outer diameter",
          "0.0413",
          Double(),
          "Outer diameter of the tube [m] (Chao and Shepherd: 41.3 mm).");
        prm.declare_entry("Wall thickness",
                          "0.00089",
                          Double(),
                          "Wall thickness of the tube [m] (0.89 mm).");
        prm.declare_entry(
          "Tube length",
          "0.914",
          Double(),
          "Length of the tube [m]; the tube runs from x = 0 (the "
          "ignition end) to x = Tube length.");
        prm.declare_entry(
          "Notch length",
          "0.0254",
          Double(),
          "Axial length of the external surface notch [m]; 0 means "
          "no notch (1, 2, 3 inch = 0.0254, 0.0508, 0.0762).");
        prm.declare_entry(
          "Notch depth",
          "0.00056",
          Double(),
          "Depth of the notch below the outer surface [m]; must be "
          "smaller than the wall thickness.");
        prm.declare_entry(
          "Notch width",
          "0.0003",
          Double(),
          "Width of the machined slot [m]: its flanks are the planes "
          "z = +-width/2, so the width is exact at every depth.");
        prm.declare_entry(
          "Notch axial position",
          "0.457",
          Double(),
          "Axial position of the notch centre [m], measured from the "
          "ignition end x = 0. The notch is centred at angle 0.");
        prm.enter_subsection("Mesh");
        {
          prm.declare_entry(
            "Cells through thickness",
            "2",
            Integer(1),
            "Number of hexahedral layers through the wall. With a notch "
            "the layers are split between the ligament below the notch "
            "and the notch depth in proportion to their thickness, at "
            "least one each.");
          prm.declare_entry(
            "Cells across notch",
            "1",
            Integer(1),
            "Number of cells across the width of the slot (the "
            "ligament below it is meshed with the same number).");
          prm.declare_entry(
            "Cell size",
            "1e-3",
            Double(),
            "Target cell size [m] around the circumference everywhere "
            "and axially along the notch and the refined zone.");
          prm.declare_entry(
            "Far-field cell size",
            "4e-3",
            Double(0),
            "Axial cell size far from the notch [m]; the axial size "
            "grows from Cell size to this value by Grading ratio per "
            "cell outside the refined zone. 0 = uniform (Cell size).");
          prm.declare_entry(
            "Grading ratio",
            "1.15",
            Double(1),
            "Ratio of the lengths of axially neighbouring cells in the "
            "graded zone (>= 1).");
          prm.declare_entry(
            "Refined zone length",
            "0.03",
            Double(0),
            "Axial length [m] on each side of the notch (or of the tube "
            "centre without a notch) that keeps Cell size before "
            "the grading starts.");
          prm.declare_entry(
            "Notch refinement levels",
            "0",
            Integer(0),
            "How many times the background cells near the notch are "
            "halved in every direction (deal.II refinement of the gmsh "
            "mesh, hanging vertices carry particles like the others): the "
            "cells whose centre lies within Notch refinement margin of the "
            "slot (axially beyond its ends, circumferentially beside its "
            "flanks, through the whole wall). This resolves the ligament "
            "below the notch with smaller particle supports there; the "
            "stable time step shrinks with the smallest cell. Needs a "
            "notch.");
          prm.declare_entry(
            "Notch refinement margin",
            "2e-3",
            Double(0),
            "Reach [m] of Notch refinement levels beyond the slot.");
          prm.declare_entry(
            "Slot sector",
            sector_names.name(SlotSector::notch_only),
            sector_names.pattern(),
            "The cells between the notch's flank planes z = +-Notch width/2 "
            "(Cells across notch of them) in the solid mesh. whole tube: "
            "the notch's cross-section extruded along the whole tube, so a "
            "row of cells Notch width wide (0.3 mm against 1 mm around the "
            "rest) runs along the notch line everywhere; the EFG reads the "
            "hoop strain 14% low in it and 8% high beside it "
            "(doc/theory.md section 2.8). notch only: beyond the notch's "
            "ends the row widens linearly over 2 Cell size to Cells across "
            "notch x Cell size (the vertices move around the circle, the "
            "flank planes stay planes), so that away from the notch the "
            "cells are those of a tube without notch; the notch itself is "
            "unchanged.");
          prm.declare_entry(
            "Shell notch strip",
            strip_names.name(ShellNotchStrip::slot),
            strip_names.pattern(),
            "Solver/Method = Mindlin shell: the notch on the mid-surface "
            "mesh. slot: a strip of elements as wide as the slot (Notch "
            "width), with the ligament's thickness (Wall thickness - Notch "
            "depth); the slot sector runs the whole tube, so its width sets "
            "the time step (0.3 mm: 28 ns in the experiment's tube). one "
            "cell: one element of Cell size across (where wider than the "
            "slot), with the thickness that keeps the hoop compliance of "
            "the slot and the wall beside it over that width, w_s / t_s = "
            "w / t_l + (w_s - w) / t; the step is then the wall's. The "
            "strip's stress is then the mean over the cell, below the "
            "ligament's by t_s / t_l.");
        }
        prm.leave_subsection();
      }
      prm.leave_subsection();
    }



    void
    GeometryParameters::parse(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Geometry");
      {
        outer_diameter       = prm.get_double("Outer diameter");
        wall_thickness       = prm.get_double("Wall thickness");
        tube_length          = prm.get_double("Tube length");
        notch_length         = prm.get_double("Notch length");
        notch_depth          = prm.get_double("Notch depth");
        notch_width          = prm.get_double("Notch width");
        notch_axial_position = prm.get_double("Notch axial position");
        prm.enter_subsection("Mesh");
        {
          cells_through_thickness = prm.get_integer("Cells through thickness");
          cells_across_notch      = prm.get_integer("Cells across notch");
          cell_size               = prm.get_double("Cell size");
          far_field_cell_size     = prm.get_double("Far-field cell size");
          grading_ratio           = prm.get_double("Grading ratio");
          refined_zone_length     = prm.get_double("Refined zone length");
          notch_refinement_levels =
            prm.get_integer("Notch refinement levels");
          notch_refinement_margin =
            prm.get_double("Notch refinement margin");
          shell_notch_strip = strip_names.parse(prm.get("Shell notch strip"));
          slot_sector       = sector_names.parse(prm.get("Slot sector"));
        }
        prm.leave_subsection();
      }
      prm.leave_subsection();
      validate();
    }



    void
    GeometryParameters::validate() const
    {
      require_positive("Outer diameter", outer_diameter);
      require_positive("Wall thickness", wall_thickness);
      require_positive("Tube length", tube_length);
      require_positive("Mesh/Cell size", cell_size);
      require_input(
        wall_thickness < outer_radius(),
        show("Wall thickness", wall_thickness) +
          " must be smaller than half of Geometry/Outer diameter = " +
          format_number(outer_diameter));
      // The cells are at least about Cell size long and wide, so the mesh
      // has at most about this many (before notch refinement); beyond the
      // bound it would not fit in memory and its cell counts overflow.
      const double max_cells = 1e8;
      const double cells = tube_length / cell_size * 2 * M_PI * outer_radius() /
                           cell_size * cells_through_thickness;
      require_input(cells <= max_cells,
                    show("Mesh/Cell size", cell_size) + " gives up to " +
                      format_number(cells) + " cells (" +
                      show("Tube length", tube_length) + ", " +
                      show("Outer diameter", outer_diameter) + ", " +
                      std::to_string(cells_through_thickness) +
                      " through the wall), more than " +
                      format_number(max_cells));
      require_input(far_field_cell_size == 0 ||
                      far_field_cell_size >= cell_size,
                    show("Mesh/Far-field cell size", far_field_cell_size) +
                      " must be 0 or at least Geometry/Mesh/Cell size");
      require_input(cell_size < tube_length,
                    show("Mesh/Cell size", cell_size) +
                      " must be smaller than Geometry/Tube length");
      // gmsh merges points closer than about 1e-8 of the model's size
      // (Geometry.Tolerance) and then fails inside its OpenMP meshing, where
      // its exception cannot be caught: a notch width or depth of 1e-9 m on
      // a 40 mm tube aborts the program. The features stay well above that.
      const double smallest = 1e-6 * std::max(tube_length, outer_diameter);
      const auto   require_resolved = [smallest](const std::string &what,
                                               const double       value) {
        require_input(value >= smallest,
                      what + " must be at least 1e-6 of the tube's size (" +
                        format_number(smallest) +
                        " m: gmsh merges closer points)");
      };
      require_resolved(show("Wall thickness", wall_thickness), wall_thickness);
      require_input(notch_length >= 0,
                    show("Notch length", notch_length) +
                      " must not be negative");
      require_input(notch_refinement_levels == 0 || has_notch(),
                    show("Mesh/Notch refinement levels",
                         notch_refinement_levels) +
                      " needs a notch (Geometry/Notch length > 0)");
      if (!has_notch())
        return;
      require_input(notch_length < tube_length,
                    show("Notch length", notch_length) +
                      " must be shorter than Geometry/Tube length");
      require_positive("Notch depth", notch_depth);
      require_input(
        notch_depth < wall_thickness,
        show("Notch depth", notch_depth) +
          " must be smaller than Geometry/Wall thickness (the notch "
          "would cut through the wall)");
      require_positive("Notch width", notch_width);
      require_resolved(show("Notch length", notch_length), notch_length);
      require_resolved(show("Notch depth", notch_depth), notch_depth);
      require_resolved(show("Notch width", notch_width), notch_width);
      require_resolved(show("Notch depth", notch_depth) +
                         ": the ligament under the notch (Wall thickness - "
                         "Notch depth = " +
                         format_number(wall_thickness - notch_depth) + " m)",
                       wall_thickness - notch_depth);
      require_input(notch_width < notch_bottom_radius(),
                    show("Notch width", notch_width) +
                      " must be smaller than the radius of the notch bottom");
      require_input(notch_start() > 0 && notch_end() < tube_length,
                    show("Notch axial position", notch_axial_position) +
                      ": the notch (length " + format_number(notch_length) +
                      ") must lie inside the tube, away from both ends");
    }
  } // namespace Geometry
} // namespace meshfrac
