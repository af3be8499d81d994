#ifndef meshfrac_postprocess_strain_gauges_h
#define meshfrac_postprocess_strain_gauges_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <meshfrac/geometry/geometry_parameters.h>
#include <meshfrac/postprocess/output_parameters.h>
#include <string>
#include <vector>

namespace meshfrac
{
  namespace Postprocess
  {
    /**
     * What the strain gauges need from a discretisation (the EFG particles
     * or the shell's mid-surface): the deformation gradient at given points
     * of the reference configuration.
     */
    class GaugeProbe
    {
    public:
      virtual ~GaugeProbe() = default;

      /**
       * Prepare the evaluation at @p points and return, for each of them,
       * whether this rank evaluates it: exactly one rank does. Throws
       * InputError naming the gauge @p names[k] of a point that lies in no
       * cell. Called once. Collective.
       */
      virtual std::vector<bool>
      locate(const std::vector<dealii::Point<3>> &points,
             const std::vector<std::string>      &names) = 0;

      /// F = I + Grad u at the points that this rank evaluates, in their
      /// order, for the current displacement. Collective.
      virtual std::vector<dealii::Tensor<2, 3>>
      deformation_gradients() const = 0;
    };



    /**
     * The strain gauges of Output/Gauge points: the true hoop strain
     * ln|F e_theta| at the point of Geometry::gauge_location() of each
     * (doc/theory.md section 7), F read from a GaugeProbe. The one place
     * that turns F into a gauge's strain, for every solver.
     */
    class StrainGauges
    {
    public:
      /// Locate the @p gauges of @p geometry with @p probe (which must
      /// outlive this object). Collective over @p comm.
      StrainGauges(const Geometry::GeometryParameters &geometry,
                   const std::vector<GaugePoint>      &gauges,
                   GaugeProbe                         &probe,
                   MPI_Comm                            comm);

      /// The names of the gauges (the columns of gauges.csv after time).
      const std::vector<std::string> &
      names() const
      {
        return gauge_names;
      }

      /// The hoop strains of all gauges, the same on every rank.
      /// Collective.
      std::vector<double>
      hoop_strains() const;

    private:
      GaugeProbe                        &probe;
      const MPI_Comm                     comm;
      std::vector<std::string>           gauge_names;
      std::vector<dealii::Tensor<1, 3>>  hoop_directions;
      std::vector<bool>                  evaluated_here;
    };
  } // namespace Postprocess
} // namespace meshfrac

#endif
