#ifndef meshfrac_tests_shell_obstacle_course_h
#define meshfrac_tests_shell_obstacle_course_h

// The shell obstacle course (doc/theory.md section 7): the static Mindlin
// shell on the standard published problems, for the tests shell_* of this
// folder and the convergence table of benchmarks/shell_obstacle_course.

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/shared_tria.h>
#include <meshfrac/shell/parametric_surface.h>
#include <meshfrac/shell/shell_static_solver.h>
#include <string>
#include <utility>
#include <vector>

namespace meshfrac_test
{
  namespace ObstacleCourse
  {
    using namespace dealii;
    using meshfrac::Shell::ShellStaticReport;
    using meshfrac::Shell::ShellStaticSolver;
    namespace Shell = meshfrac::Shell;

    /**
     * The result of one obstacle-course problem: the checked displacement,
     * its published reference (doc/verification.md section 5)
     * and the size of the discretisation.
     */
    struct ObstacleResult
    {
      double             value     = 0;
      double             reference = 0;
      unsigned long long n_dofs    = 0;

      double
      relative_error() const
      {
        return value / reference - 1;
      }
    };

    namespace internal
    {
      /// The unit vector e_d.
      inline Tensor<1, 3>
      unit(const unsigned int d)
      {
        Tensor<1, 3> e;
        e[d] = 1;
        return e;
      }

      inline const Tensor<1, 3> e_x = unit(0), e_y = unit(1), e_z = unit(2);

      /// |a - b| below round-off of the problem's scale @p length.
      inline bool
      near(const double a, const double b, const double length)
      {
        return std::abs(a - b) <= 1e-9 * length;
      }

      /**
       * The symmetry plane x_d = @p value: no displacement along e_d, no
       * rotation about the two axes in the plane.
       */
      inline void
      symmetry_plane(ShellStaticSolver &solver,
                     const unsigned int d,
                     const double       value,
                     const double       length)
      {
        const auto on = [=](const Point<3> &x) {
          return near(x[d], value, length);
        };
        solver.fix_displacement(on, unit(d));
        for (unsigned int axis = 0; axis < 3; ++axis)
          if (axis != d)
            solver.fix_rotation(on, unit(axis));
      }

      /// A section of @p thickness of material id 0.
      inline Shell::ShellSection
      section(const double E, const double nu, const double thickness)
      {
        Shell::ShellSection result;
        result.youngs_modulus = E;
        result.poissons_ratio = nu;
        result.thicknesses[0] = thickness;
        return result;
      }

      /**
       * The exact director of the cylinders around the x axis: the radial
       * direction. (Averaged cell normals are one-sided at a symmetry
       * plane - the chord normal of the boundary cell - and would couple
       * the symmetry conditions of both rotations.)
       */
      inline Tensor<1, 3>
      cylinder_normal(const Point<3> &x)
      {
        return Tensor<1, 3>({0., x[1], x[2]});
      }

      /// The exact director of the spheres around the origin.
      inline Tensor<1, 3>
      sphere_normal(const Point<3> &x)
      {
        return x;
      }

      /// The edge support of square_plate().
      enum class PlateSupport
      {
        /// w = 0 and the twist rotation along the edge fixed.
        simply_supported,
        /// w = 0 and both rotations fixed.
        clamped
      };

      /// The plate supports by name, in the order of the tests' tables.
      inline const std::vector<std::pair<std::string, PlateSupport>>
        plate_supports{{"simply supported", PlateSupport::simply_supported},
                       {"clamped", PlateSupport::clamped}};

      /**
       * The cylinder of radius @p R around the x axis over x in [0, @p
       * length], angle phi from the +z axis towards +y in [0, @p arc], as an
       * n x n mesh with outward normals.
       */
      inline void
      cylinder_segment(Triangulation<2, 3> &tria,
                       const unsigned int   n,
                       const double         R,
                       const double         length,
                       const double         arc)
      {
        Shell::create_parametric_surface(
          tria, n, n, [=](const double xi, const double eta) {
            return Point<3>(xi * length,
                            R * std::sin(eta * arc),
                            R * std::cos(eta * arc));
          });
      }
    } // namespace internal
    using namespace internal;



    inline ObstacleResult
    scordelis_lo_roof(const unsigned int n, const MPI_Comm comm)
    {
      const double R = 25, L = 50, arc = 40 * M_PI / 180;
      parallel::shared::Triangulation<2, 3> tria(comm);
      cylinder_segment(tria, n, R, L / 2, arc);
      ShellStaticSolver solver(tria, section(4.32e8, 0, 0.25), cylinder_normal);
      const auto        diaphragm = [=](const Point<3> &x) {
        return near(x[0], L / 2, L);
      };
      solver.fix_displacement(diaphragm, e_y);
      solver.fix_displacement(diaphragm, e_z);
      symmetry_plane(solver, 0, 0, L);
      symmetry_plane(solver, 1, 0, L);
      solver.add_surface_load(
        [](const Point<3> &, const Tensor<1, 3> &) { return -90 * e_z; });
      const ShellStaticReport report = solver.solve();
      const Point<3>          edge(0, R * std::sin(arc), R * std::cos(arc));
      return {-solver.vertex_displacement(edge)[2], 0.3024, report.n_dofs};
    }



    inline ObstacleResult
    pinched_cylinder(const unsigned int n, const MPI_Comm comm)
    {
      const double                          R = 300, L = 600;
      parallel::shared::Triangulation<2, 3> tria(comm);
      cylinder_segment(tria, n, R, L / 2, M_PI / 2);
      ShellStaticSolver solver(tria, section(3e6, 0.3, 3), cylinder_normal);
      const auto        diaphragm = [=](const Point<3> &x) {
        return near(x[0], L / 2, L);
      };
      solver.fix_displacement(diaphragm, e_y);
      solver.fix_displacement(diaphragm, e_z);
      for (unsigned int d = 0; d < 3; ++d)
        symmetry_plane(solver, d, 0, L);
      // A quarter of one of the two unit forces.
      const Point<3> load_point(0, 0, R);
      solver.add_point_load(load_point, -0.25 * e_z);
      const ShellStaticReport report = solver.solve();
      return {-solver.vertex_displacement(load_point)[2],
              1.8248e-5,
              report.n_dofs};
    }



    inline ObstacleResult
    pinched_hemisphere(const unsigned int n, const MPI_Comm comm)
    {
      const double                          R = 10, hole = 18 * M_PI / 180;
      parallel::shared::Triangulation<2, 3> tria(comm);
      // Azimuth psi from +x towards +y, polar angle theta from the equator
      // (theta = 0) up to the hole (theta = 72 degrees).
      Shell::create_parametric_surface(
        tria, n, n, [=](const double xi, const double eta) {
          const double psi = xi * M_PI / 2, theta = eta * (M_PI / 2 - hole);
          return Point<3>(R * std::cos(theta) * std::cos(psi),
                          R * std::cos(theta) * std::sin(psi),
                          R * std::sin(theta));
        });
      ShellStaticSolver solver(tria,
                               section(6.825e7, 0.3, 0.04),
                               sphere_normal);
      symmetry_plane(solver, 0, 0, R);
      symmetry_plane(solver, 1, 0, R);
      // The loads have no resultant along z: one vertex held in z removes
      // the rigid translation without a reaction.
      const Point<3> out(R, 0, 0), in(0, R, 0);
      solver.fix_displacement([=](const Point<3> &x) { return x == out; }, e_z);
      // Half of each force of 2 on the quarter.
      solver.add_point_load(out, e_x);
      solver.add_point_load(in, -e_y);
      const ShellStaticReport report = solver.solve();
      return {solver.vertex_displacement(out)[0], 0.094, report.n_dofs};
    }



    inline ObstacleResult
    square_plate(const unsigned int n,
                 const double       slenderness,
                 const PlateSupport support,
                 const MPI_Comm     comm)
    {
      const double a = 1, t = a / slenderness, E = 1e6, nu = 0.3, q = 1;
      const double D = E * t * t * t / (12 * (1 - nu * nu));
      parallel::shared::Triangulation<2, 3> tria(comm);
      Shell::create_parametric_surface(tria,
                                       n,
                                       n,
                                       [=](const double xi, const double eta) {
                                         return Point<3>(xi * a, eta * a, 0);
                                       });
      ShellStaticSolver solver(tria, section(E, nu, t));
      const bool        clamped = support == PlateSupport::clamped;
      for (unsigned int d = 0; d < 2; ++d)
        {
          const auto edge = [=](const Point<3> &x) {
            return near(x[d], 0, a) || near(x[d], a, a);
          };
          for (const Tensor<1, 3> &direction : {e_x, e_y, e_z})
            solver.fix_displacement(edge, direction);
          // The twist: rotation about the edge normal e_d.
          solver.fix_rotation(edge, unit(d));
          if (clamped)
            solver.fix_rotation(edge, d == 0 ? e_y : e_x);
        }
      solver.add_surface_load(
        [=](const Point<3> &, const Tensor<1, 3> &) { return q * e_z; });
      const ShellStaticReport report = solver.solve();
      const double w = solver.vertex_displacement(Point<3>(a / 2, a / 2, 0))[2];
      return {w * D / (q * a * a * a * a),
              clamped ? 0.00126 : 0.00406,
              report.n_dofs};
    }
  } // namespace ObstacleCourse
} // namespace meshfrac_test

#endif
