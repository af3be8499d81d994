#ifndef meshfrac_shell_tube_shell_h
#define meshfrac_shell_tube_shell_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/tria.h>
#include <meshfrac/geometry/geometry_parameters.h>
#include <meshfrac/material/material_parameters.h>
#include <meshfrac/shell/shell_section.h>
#include <meshfrac/shell/shell_static_solver.h>
#include <string>

namespace meshfrac
{
  namespace Shell
  {
    /**
     * Write the tube's mid-surface mesh (Geometry::write_mid_surface_mesh())
     * to @p msh_file on rank 0 and read it into @p triangulation (empty).
     * Collective.
     */
    void
    create_tube_mid_surface(const Geometry::GeometryParameters &geometry,
                            const std::string                  &msh_file,
                            dealii::Triangulation<2, 3>        &triangulation);

    /**
     * The section of the tube's shell: Material/Young's modulus and
     * Poisson's ratio, Geometry/Wall thickness on the wall cells,
     * Geometry::GeometryParameters::shell_strip_thickness() on the notch
     * strip (the ligament under the notch for Mesh/Shell notch strip =
     * slot).
     */
    Shell::ShellSection
    tube_section(const Geometry::GeometryParameters &geometry,
                 const Material::MaterialParameters &material);

    /// The exact director of the tube's mid-surface: radial, (0, y, z).
    dealii::Tensor<1, 3>
    tube_director(const dealii::Point<3> &x);

    /**
     * The supports of the tube of @p geometry on @p triangulation (the
     * solver's): the hoop displacement is zero at the three vertices of the
     * ignition end nearest to 0, 120 and 240 degrees, and the axial
     * displacement at all vertices of the ignition end (or, if
     * @p fixed_ends, of both ends, together with the rotation about the
     * hoop direction there: u_x = 0 through the thickness, as the EFG holds
     * the end faces). With free ends this is statically determinate: a load
     * without resultant (a pressure) has no reaction.
     */
    void
    add_tube_supports(ShellStaticSolver                  &solver,
                      const dealii::Triangulation<2, 3>  &triangulation,
                      const Geometry::GeometryParameters &geometry,
                      bool                                fixed_ends);
  } // namespace Shell
} // namespace meshfrac

#endif
