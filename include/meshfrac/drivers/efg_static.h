#ifndef meshfrac_drivers_efg_static_h
#define meshfrac_drivers_efg_static_h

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
     * The static linear EFG analysis of the tube (Solver/Method = EFG,
     * Analysis = static, End time > 0) on the background mesh
     * @p triangulation: linear elasticity with Material/Young's modulus and
     * Poisson's ratio under the wall pressure of the Loading model at the
     * End time, applied as a dead load on the inner surface (for a constant
     * pressure reached over the Ramp time: its value then); the notch slot
     * is a void for the visibility criterion; Axial constraint = fixed ends
     * prescribes u_x = 0 on both ends (Nitsche), free leaves the rigid modes
     * to EFGSolid::EFGStaticSolver. Writes to @p directory
     *
     *  - gauges.csv: time (the End time) and, in one row, the true hoop
     *    strain ln|F e_theta| with F = I + Grad u_h at the point of
     *    Geometry::gauge_location() of every Output/Gauge points entry;
     *  - solution.pvd with one .pvtu/.vtu point cloud of the particles (at
     *    their reference positions): displacement u_h(X_I), the von Mises
     *    and max principal stress of Grad u_h(X_I), and the fields of the
     *    explicit output that a static elastic solution has trivially
     *    (velocity, equivalent plastic strain, damage: 0; temperature: the
     *    initial temperature);
     *
     * and fills @p summary with the contract keys and the solver's report
     * (iterations, residual, free rigid modes). Collective.
     */
    void
    run_efg_static(
      const Parameters                                      &parameters,
      const dealii::parallel::distributed::Triangulation<3> &triangulation,
      const std::string                                     &directory,
      Postprocess::RunSummary                               &summary,
      std::ostream                                          &out);
  } // namespace Drivers
} // namespace meshfrac

#endif
