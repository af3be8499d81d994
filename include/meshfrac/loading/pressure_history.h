#ifndef meshfrac_loading_pressure_history_h
#define meshfrac_loading_pressure_history_h

#include <deal.II/base/array_view.h>
#include <memory>
#include <meshfrac/loading/loading_parameters.h>

namespace meshfrac
{
  namespace Loading
  {
    /**
     * The wall pressure p(x, t) that the structural solver applies as a
     * follower load on the inner surface (t dA = -p J F^-T N dA0). x is the
     * axial position measured from the ignition end of the tube, t the time
     * since ignition (or since the start of a constant-pressure load).
     * The structural solver calls prepare(t) before it asks for pressures at
     * times up to t: a load that evolves with the structure (venting,
     * VentedTaylorWavePressure) moves on there; the others are immutable
     * after construction, and pressure() is thread safe for all.
     */
    class PressureHistory
    {
    public:
      virtual ~PressureHistory() = default;

      /// Make the pressures up to time @p t [s] available (default: they
      /// are).
      virtual void
      prepare(double t);

      /// The pressure [Pa] at axial position @p x [m] at time @p t [s].
      virtual double
      pressure(double x, double t) const = 0;

      /**
       * The pressures at many wall points at one time: @p p[i] =
       * pressure(@p x[i], @p t). The arrays have equal sizes. The default
       * calls pressure(); tables override it to locate the time once.
       */
      virtual void
      pressures(const dealii::ArrayView<const double> &x,
                double                                 t,
                const dealii::ArrayView<double>       &p) const;
    };



    /**
     * Create the PressureHistory that @p parameters describe, for a tube of
     * length @p tube_length [m] and a run to @p end_time [s] (a pressure
     * table must cover both: InputError otherwise, as for a missing or
     * malformed table or a table computed for a different gas).
     */
    std::unique_ptr<PressureHistory>
    create_pressure_history(const LoadingParameters &parameters,
                            double                   tube_length,
                            double                   end_time);
  } // namespace Loading
} // namespace meshfrac

#endif
