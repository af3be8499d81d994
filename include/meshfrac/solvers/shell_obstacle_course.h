#ifndef meshfrac_solvers_shell_obstacle_course_h
#define meshfrac_solvers_shell_obstacle_course_h

#include <deal.II/base/mpi.h>
#include <string>

namespace meshfrac
{
  namespace Solvers
  {
    /**
     * The result of one obstacle-course problem: the checked displacement,
     * its published reference (verification.md, "Shell obstacle course")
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

    /**
     * Scordelis-Lo roof (R = 25, L = 50, t = 0.25, 80 degree arc,
     * E = 4.32e8, nu = 0, gravity 90 per unit area, rigid diaphragms at the
     * curved ends): one quarter (symmetry at mid-span and at the crown) on
     * an @p n x @p n mesh; value: the downward displacement at the middle of
     * the free edge (reference 0.3024). Collective over @p comm.
     */
    ObstacleResult
    scordelis_lo_roof(unsigned int n, MPI_Comm comm);

    /**
     * Pinched cylinder with rigid end diaphragms (R = 300, L = 600, t = 3,
     * E = 3e6, nu = 0.3, two opposite unit forces at mid-length): one
     * octant on an @p n x @p n mesh; value: the radial displacement under
     * the load (reference 1.8248e-5). Collective.
     */
    ObstacleResult
    pinched_cylinder(unsigned int n, MPI_Comm comm);

    /**
     * Pinched hemisphere with an 18 degree hole (R = 10, t = 0.04,
     * E = 6.825e7, nu = 0.3, forces 2 alternately outwards and inwards at
     * 90 degree intervals on the free equator): one quarter on an
     * @p n x @p n mesh; value: the displacement under an outward force
     * along it (reference 0.094). Collective.
     */
    ObstacleResult
    pinched_hemisphere(unsigned int n, MPI_Comm comm);

    /**
     * Square plate of side a = 1 and thickness a / @p slenderness under a
     * uniform load q on an @p n x @p n mesh, "simply supported" (w = 0 and
     * the twist rotation along the edge fixed: the hard support that has
     * Kirchhoff's as thin limit) or "clamped" (w = 0, both rotations);
     * value: the centre deflection in units of q a^4 / D,
     * D = E t^3 / (12 (1 - nu^2)) (reference, the Kirchhoff limit: 0.00406
     * and 0.00126). Collective.
     */
    ObstacleResult
    square_plate(unsigned int       n,
                 double             slenderness,
                 const std::string &support,
                 MPI_Comm           comm);
  } // namespace Solvers
} // namespace meshfrac

#endif
