#ifndef meshfrac_solvers_shell_explicit_solver_h
#define meshfrac_solvers_shell_explicit_solver_h

#include <meshfrac/application/parameters.h>
#include <meshfrac/postprocess/run_summary.h>
#include <ostream>
#include <string>

namespace meshfrac
{
  namespace Drivers
  {
    /**
     * The explicit Mindlin shell run (Solver/Method = Mindlin shell,
     * Analysis = explicit dynamics, End time > 0), finite rotations: the
     * tube's mid-surface mesh (create_tube_mid_surface(), tube_section(),
     * tube_director()) as a ShellExplicitSystem with the Material model in
     * plane stress through the thickness, the pressure of the Loading model
     * acting on the current mid-surface as p r_i / r_m (follower load; r_i
     * / r_m of the reference), for Axial constraint = fixed ends u_x = 0
     * through the thickness at both ends (the axial displacement of the
     * mid-surface and the rotation about the hoop direction; free
     * otherwise),
     * integrated with CentralDifference to the end time. With
     * Fracture/Enable, after every step the cells whose max principal
     * stress reaches Critical stress factor x Material/Yield stress are
     * eroded (ShellExplicitSystem::erode_overstressed_cells()). Writes to
     * @p directory the files of run_efg_explicit_dynamics():
     *
     *  - statistics.csv with the same columns; broken_bonds holds the
     *    number of eroded elements, fragments is 1, the crack columns are 0,
     *    plastic_work the plastic work of all integration points;
     *  - gauges.csv: the true hoop strain ln|F e_theta| on the mid-surface
     *    at every Output/Gauge points entry (gauge_location()), evaluated on
     *    the rank owning the cell of the point;
     *  - solution.pvd (Shell::SolutionSeries) every Output interval and at
     *    the end;
     *
     * and fills @p summary with the contract keys (n_particles: vertices,
     * n_quadrature_points: stiffness points; eroded_elements). A run stopped
     * by the instability guard writes a final row and output, then rethrows.
     * Collective.
     */
    void
    run_shell_explicit_dynamics(const Parameters        &parameters,
                                const std::string       &directory,
                                Postprocess::RunSummary &summary,
                                std::ostream            &out);
  } // namespace Drivers
} // namespace meshfrac

#endif
