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



    DirectorFrame
    rotated(const DirectorFrame &frame, const dealii::Tensor<1, 3> &rotation)
    {
      const double angle = rotation.norm();
      if (angle == 0)
        return frame;
      const dealii::Tensor<1, 3> axis = rotation / angle;
      const double               c = std::cos(angle), s = std::sin(angle);
      // R x = c x + s (a x x) + (1 - c) (a . x) a.
      const auto rotate = [&](const dealii::Tensor<1, 3> &x) {
        return c * x + s * dealii::cross_product_3d(axis, x) +
               (1 - c) * (axis * x) * axis;
      };
      DirectorFrame result;
      result.director = rotate(frame.director);
      result.director /= result.director.norm();
      result.v1 = rotate(frame.v1);
      result.v1 -= (result.v1 * result.director) * result.director;
      result.v1 /= result.v1.norm();
      result.v2 = dealii::cross_product_3d(result.director, result.v1);
      return result;
    }
  } // namespace Shell
} // namespace meshfrac
