#include <cmath>
#include <meshfrac/drivers/crack_venting.h>

namespace meshfrac
{
  namespace Drivers
  {
    CrackVenting::CrackVenting(Loading::ReflectedTaylorWavePressure &load,
                               const double                          interval,
                               const std::string                    &directory,
                               const MPI_Comm                        comm)
      : load(load)
      , interval(interval)
      , file(directory + "/venting.csv",
             {"time", "vent_area", "vented_mass", "vent_pressure"},
             comm)
    {
    }



    void
    CrackVenting::after_step(const Fracture::CrackTipPropagation &tips,
                             const Fracture::CrackableBody       &body,
                             const double                         time)
    {
      const long now = std::lround(std::floor(time / interval));
      if (now <= last_interval)
        return;
      last_interval = now;
      std::vector<Loading::ReflectedTaylorWavePressure::Opening> openings;
      area = 0;
      // The wall pressure over the openings, weighted by their areas.
      double pressure = 0;
      for (const Fracture::CrackTipPropagation::Opening &o :
           tips.openings(body))
        if (o.area > 0)
          {
            openings.push_back({o.centre[0], o.area});
            area += o.area;
            pressure += o.area * load.pressure(o.centre[0], time);
          }
      load.set_openings(openings);
      file.add_row(
        {time, area, load.vented_mass(), area > 0 ? pressure / area : 0.});
    }



    void
    CrackVenting::summarise(Postprocess::RunSummary &summary) const
    {
      summary.solver_keys.set("vent_area", area);
      summary.solver_keys.set("vented_mass", load.vented_mass());
    }



    void
    CrackVenting::serialize(Archive &archive)
    {
      archive.section("CrackVenting");
      archive &last_interval &area &file;
      load.serialize(archive);
    }
  } // namespace Drivers
} // namespace meshfrac
