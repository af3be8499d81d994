#include <algorithm>
#include <cmath>
#include <deal.II/grid/grid_in.h>
#include <limits>
#include <meshfrac/core/mpi_tools.h>
#include <meshfrac/geometry/mid_surface_mesher.h>
#include <meshfrac/shell/tube_shell.h>

namespace meshfrac
{
  namespace Shell
  {
    using namespace dealii;

    namespace
    {
      /// The hoop direction e_x x (0, y, z) / |(0, y, z)| at @p x.
      Tensor<1, 3>
      hoop_direction(const Point<3> &x)
      {
        const double r = std::hypot(x[1], x[2]);
        return Tensor<1, 3>({0., -x[2] / r, x[1] / r});
      }
    } // namespace



    void
    create_tube_mid_surface(const Geometry::GeometryParameters &geometry,
                            const std::string                  &msh_file,
                            Triangulation<2, 3>                &triangulation)
    {
      run_on_root(triangulation.get_communicator(), [&]() {
        Geometry::write_mid_surface_mesh(geometry, msh_file);
      });
      GridIn<2, 3> grid_in;
      grid_in.attach_triangulation(triangulation);
      grid_in.read_msh(msh_file);
    }



    Shell::ShellSection
    tube_section(const Geometry::GeometryParameters &geometry,
                 const Material::MaterialParameters &material)
    {
      Shell::ShellSection section;
      section.youngs_modulus = material.youngs_modulus;
      section.poissons_ratio = material.poissons_ratio;
      section.thicknesses[Geometry::MidSurfaceIds::wall] =
        geometry.wall_thickness;
      section.thicknesses[Geometry::MidSurfaceIds::notch_strip] =
        geometry.shell_strip_thickness();
      return section;
    }



    Tensor<1, 3>
    tube_director(const Point<3> &x)
    {
      return Tensor<1, 3>({0., x[1], x[2]});
    }



    void
    add_tube_supports(ShellStaticSolver                  &solver,
                      const Triangulation<2, 3>          &triangulation,
                      const Geometry::GeometryParameters &geometry,
                      const bool                          fixed_ends)
    {
      const double length = geometry.tube_length;
      const auto   at_end = [=](const Point<3> &x, const double end) {
        return std::abs(x[0] - end) <= 1e-9 * length;
      };
      solver.fix_displacement(
        [=](const Point<3> &x) {
          return at_end(x, 0) || (fixed_ends && at_end(x, length));
        },
        Tensor<1, 3>({1., 0., 0.}));
      // Fixed ends hold u_x through the thickness (as the EFG's end faces):
      // no rotation about the hoop direction, which would move the fibre
      // points axially.
      if (fixed_ends)
        solver.fix_rotation(
          [=](const Point<3> &x) { return at_end(x, 0) || at_end(x, length); },
          hoop_direction);
      std::vector<Point<3>> supports;
      for (const double angle : {0., 2 * M_PI / 3, -2 * M_PI / 3})
        {
          Point<3> best;
          double   distance = std::numeric_limits<double>::max();
          for (const Point<3> &x : triangulation.get_vertices())
            {
              // The angle between the vertex's direction and the target.
              const double gap = std::abs(
                std::remainder(std::atan2(x[2], x[1]) - angle, 2 * M_PI));
              if (at_end(x, 0) && gap < distance)
                {
                  best     = x;
                  distance = gap;
                }
            }
          supports.push_back(best);
        }
      solver.fix_displacement(
        [supports](const Point<3> &x) {
          return std::find(supports.begin(), supports.end(), x) !=
                 supports.end();
        },
        hoop_direction);
    }
  } // namespace Shell
} // namespace meshfrac
