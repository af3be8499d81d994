#include <cmath>
#include <meshfrac/shell/director_frame.h>
#include <stdexcept>

namespace meshfrac
{
  namespace Shell
  {
    DirectorFrame
    make_director_frame(const dealii::Tensor<1, 3> &normal)
    {
      const double length = normal.norm();
      if (!(length > 0))
        throw std::runtime_error("a shell director must not be zero");
      DirectorFrame frame;
      frame.director = normal / length;
      dealii::Tensor<1, 3> axis;
      axis[std::abs(frame.director[0]) < std::sqrt(0.5) ? 0 : 1] = 1;
      frame.v1 = dealii::cross_product_3d(axis, frame.director);
      frame.v1 /= frame.v1.norm();
      frame.v2 = dealii::cross_product_3d(frame.director, frame.v1);
      return frame;
    }
  } // namespace Shell
} // namespace meshfrac
