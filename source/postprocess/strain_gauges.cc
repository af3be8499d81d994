#include <cmath>
#include <meshfrac/geometry/gauge_location.h>
#include <meshfrac/postprocess/strain_gauges.h>

namespace meshfrac
{
  namespace Postprocess
  {
    StrainGauges::StrainGauges(const Geometry::GeometryParameters &geometry,
                               const std::vector<GaugePoint>      &gauges,
                               GaugeProbe                         &probe,
                               const MPI_Comm                      comm)
      : probe(probe)
      , comm(comm)
    {
      std::vector<dealii::Point<3>> points;
      for (const auto &gauge : gauges)
        {
          const auto [point, hoop] =
            Geometry::gauge_location(geometry,
                                     gauge.axial_position,
                                     gauge.angle_degrees);
          points.push_back(point);
          hoop_directions.push_back(hoop);
          gauge_names.push_back(gauge.name);
        }
      evaluated_here = probe.locate(points, gauge_names);
    }



    std::vector<double>
    StrainGauges::hoop_strains() const
    {
      const std::vector<dealii::Tensor<2, 3>> F = probe.deformation_gradients();
      std::vector<double> strain(hoop_directions.size(), 0.);
      for (unsigned int k = 0, here = 0; k < strain.size(); ++k)
        if (evaluated_here[k])
          strain[k] = std::log((F[here++] * hoop_directions[k]).norm());
      dealii::Utilities::MPI::sum(strain, comm, strain);
      return strain;
    }
  } // namespace Postprocess
} // namespace meshfrac
