#ifndef meshfrac_drivers_shell_static_h
#define meshfrac_drivers_shell_static_h

#include <meshfrac/application/parameters.h>
#include <meshfrac/postprocess/run_summary.h>
#include <ostream>
#include <string>

namespace meshfrac
{
  namespace Drivers
  {
    /**
     * The static linear shell analysis of the tube (Solver/Method = Mindlin
     * shell, Analysis = static, End time > 0): the mid-surface mesh of
     * Geometry::write_mid_surface_mesh() (written to @p directory as
     * mid_surface.msh) with tube_section() and tube_director(); the wall
     * pressure of the Loading model at the End time acts on the mid-surface
     * as p r_i / r_m (the resultant of p on the inner surface, per unit
     * mid-surface area); add_tube_supports() with fixed ends if Boundary
     * conditions/Axial constraint = fixed ends. Writes to
     * @p directory gauges.csv (time and the true hoop strain ln|F e_theta|
     * on the mid-surface at every Output/Gauge points entry; notch gauges
     * read the notch strip) and solution.pvd (see
     * ShellStaticSolver::write_solution()), and fills @p summary with the
     * contract keys (n_particles: the number of vertices) and the gauge
     * strains (gauge_hoop_strains). Collective.
     */
    void
    run_shell_static(const Parameters        &parameters,
                     const std::string       &directory,
                     Postprocess::RunSummary &summary,
                     std::ostream            &out);
  } // namespace Drivers
} // namespace meshfrac

#endif
