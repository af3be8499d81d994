#ifndef meshfrac_drivers_efg_explicit_dynamics_h
#define meshfrac_drivers_efg_explicit_dynamics_h

#include <deal.II/distributed/tria.h>
#include <meshfrac/application/parameters.h>
#include <meshfrac/postprocess/run_summary.h>
#include <ostream>
#include <string>

namespace meshfrac
{
  namespace Drivers
  {
    /**
     * The explicit total-Lagrangian EFG run (Solver/Method = EFG,
     * Analysis = explicit dynamics, End time > 0) on the background mesh
     * @p triangulation: builds the EFGExplicitSystem (notch as a void for
     * the visibility criterion), integrates with CentralDifference to the
     * end time and writes to @p directory
     *
     *  - statistics.csv: time, step, dt, kinetic_energy, internal_energy,
     *    plastic_work, external_work, broken_bonds, fragments (0: no
     *    fracture yet), energy_error = |kinetic + internal - external| /
     *    (largest of these energies so far) - every Statistics interval;
     *  - gauges.csv: time and the true hoop strain ln|F e_theta| of every
     *    Output/Gauge points entry at the mid-wall point (x, R_m cos theta,
     *    R_m sin theta) of Geometry::gauge_location(), evaluated
     *    with the MLS functions on the rank owning the cell of the point;
     *  - solution.pvd with .pvtu/.vtu point clouds of the particles (at
     *    their reference positions): displacement u_h(X_I), velocity
     *    v_h(X_I), and the lumped L2 projections of the von Mises and max
     *    principal Cauchy stress, equivalent plastic strain, temperature;
     *    damage (0), every Output interval and at the end;
     *
     * and fills @p summary with the contract keys. A run stopped by the
     * instability guard writes a final output and statistics row, then
     * rethrows the diagnostic. Progress lines go to @p out (rank 0).
     * Checkpoints (Output/Checkpoint interval, Checkpoint wall time) hold
     * the triangulation, the system, the fracture and the records; with
     * @p resume_from (a checkpoint directory; empty: a new run) the run
     * goes on from that checkpoint (the caller has loaded the triangulation
     * from it). Collective.
     */
    void
    run_efg_explicit_dynamics(
      const Parameters                                      &parameters,
      const dealii::parallel::distributed::Triangulation<3> &triangulation,
      const std::string                                     &directory,
      Postprocess::RunSummary                               &summary,
      std::ostream                                          &out,
      const std::string                                     &resume_from = "");
  } // namespace Drivers
} // namespace meshfrac

#endif
