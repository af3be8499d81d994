#include <algorithm>
#include <cmath>
#include <meshfrac/loading/taylor_zeldovich.h>

namespace meshfrac
{
  namespace Loading
  {
    TaylorZeldovich::TaylorZeldovich(const CJState &cj)
      : cj(cj)
    {
    }



    double
    TaylorZeldovich::sound_speed_ratio(const double x, const double t) const
    {
      const double g     = cj.gamma;
      const double speed = std::max(x / t, cj.plateau_sound_speed);
      return 1 + (g - 1) / (g + 1) * (speed / cj.plateau_sound_speed - 1);
    }



    double
    TaylorZeldovich::pressure(const double x, const double t) const
    {
      if (t <= 0 || x > cj.detonation_speed * t)
        return cj.initial_pressure;
      const double g = cj.gamma;
      return cj.plateau_pressure *
             std::pow(sound_speed_ratio(x, t), 2 * g / (g - 1));
    }



    double
    TaylorZeldovich::velocity(const double x, const double t) const
    {
      if (t <= 0 || x > cj.detonation_speed * t ||
          x < cj.plateau_sound_speed * t)
        return 0;
      return 2 / (cj.gamma + 1) * (x / t - cj.plateau_sound_speed);
    }



    const CJState &
    TaylorZeldovich::cj_state() const
    {
      return cj;
    }
  } // namespace Loading
} // namespace meshfrac
