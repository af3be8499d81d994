#ifndef meshfrac_geometry_geometry_parameters_h
#define meshfrac_geometry_geometry_parameters_h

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
      double outer_diameter       = 0.0413;
      double wall_thickness       = 0.00089;
      double tube_length          = 0.914;
      double notch_length         = 0.0254;
      double notch_depth          = 0.00056;
      double notch_width          = 0.0003;
      double notch_axial_position = 0.457;

      unsigned int cells_through_thickness = 2;
      unsigned int cells_across_notch      = 1;
      double       cell_size               = 1e-3;
      double       far_field_cell_size     = 4e-3;
      double       grading_ratio           = 1.15;
      double       refined_zone_length     = 0.03;
      /// Times the background cells near the notch are halved (deal.II
      /// refinement after reading the gmsh mesh).
      unsigned int notch_refinement_levels = 0;
      /// Reach of that refinement beyond the slot [m].
      double notch_refinement_margin = 2e-3;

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

      double
      outer_radius() const
      {
        return 0.5 * outer_diameter;
      }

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

      bool
      has_notch() const
      {
        return notch_length > 0;
      }

      double
      notch_start() const
      {
        return notch_axial_position - 0.5 * notch_length;
      }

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
