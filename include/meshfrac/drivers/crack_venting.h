#ifndef meshfrac_drivers_crack_venting_h
#define meshfrac_drivers_crack_venting_h

#include <meshfrac/core/archive.h>
#include <meshfrac/fracture/crack_tip_propagation.h>
#include <meshfrac/fracture/crackable_body.h>
#include <meshfrac/loading/reflected_taylor_wave_pressure.h>
#include <meshfrac/postprocess/csv_writer.h>
#include <meshfrac/postprocess/run_summary.h>
#include <string>

namespace meshfrac
{
  namespace Drivers
  {
    /**
     * Loading/Venting = through cracks (doc/theory.md section 5.6): every
     * row interval of the load's gas run, the area the cracks' faces have
     * opened (CrackTipPropagation::openings()) becomes the openings of the
     * load's vented closed-tube run (ReflectedTaylorWavePressure), so that
     * the gas of the next rows leaves through them.
     */
    class CrackVenting
    {
    public:
      /// Vent @p load (which must outlive this object) every @p interval
      /// [s] of simulated time; venting.csv goes to @p directory (rank 0
      /// of @p comm writes).
      CrackVenting(Loading::ReflectedTaylorWavePressure &load,
                   double                                interval,
                   const std::string                    &directory,
                   MPI_Comm                              comm);

      /// After the step that reached @p time: at the first step of a new
      /// interval, give the load the openings of the cracks of @p tips in
      /// @p body. Collective.
      void
      after_step(const Fracture::CrackTipPropagation &tips,
                 const Fracture::CrackableBody       &body,
                 double                               time);

      /// The summary keys vent_area (the opened area at the last update
      /// [m^2]) and vented_mass (the gas that has left [kg]).
      void
      summarise(Postprocess::RunSummary &summary) const;

      /// Write or read the state, with the load's vented run (a
      /// checkpoint).
      void
      serialize(Archive &archive);

    private:
      Loading::ReflectedTaylorWavePressure &load;
      const double                          interval;
      /// The index of the interval of the last update (-1: none yet).
      long last_interval = -1;
      /// The opened area at the last update [m^2].
      double area = 0;
      /// venting.csv.
      Postprocess::CsvWriter file;
    };
  } // namespace Drivers
} // namespace meshfrac

#endif
