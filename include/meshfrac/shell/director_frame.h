#ifndef meshfrac_shell_director_frame_h
#define meshfrac_shell_director_frame_h

#include <deal.II/base/tensor.h>

namespace meshfrac
{
  namespace Shell
  {
    /**
     * The orthonormal frame of a shell node: the director V (the unit fibre
     * through the thickness) and the two rotation axes v1, v2 perpendicular
     * to it, (v1, v2, V) right-handed. The node's rotation degrees of
     * freedom are alpha about v1 and beta about v2: a small rotation moves
     * the director by -alpha v2 + beta v1.
     */
    struct DirectorFrame
    {
      /// The director V, the unit fibre through the thickness.
      dealii::Tensor<1, 3> director;
      /// The unit axis v1 of the rotation alpha, normal to V.
      dealii::Tensor<1, 3> v1;
      /// The unit axis v2 = V x v1 of the rotation beta.
      dealii::Tensor<1, 3> v2;
    };

    /**
     * The frame of the director along @p normal (need not be unit length):
     * v1 = e_x x V / |e_x x V| (or e_y x V / |e_y x V| if V is within about
     * 45 degrees of e_x), v2 = V x v1. For a tube along x with radial
     * directors, v1 is the hoop direction and v2 = e_x. Throws if @p normal
     * is zero.
     */
    DirectorFrame
    make_director_frame(const dealii::Tensor<1, 3> &normal);

    /**
     * The frame @p frame rotated by the finite rotation exp([theta]x) of the
     * rotation vector @p rotation (Rodrigues' formula: axis theta/|theta|,
     * angle |theta|), all three vectors alike, then re-orthonormalised
     * (director normalised, v1 made normal to it, v2 = V x v1) so that
     * round-off does not accumulate over many steps. A rotation vector
     * alpha v1 + beta v2 moves the director by -alpha v2 + beta v1 to first
     * order, as the rotation degrees of freedom do.
     */
    DirectorFrame
    rotated(const DirectorFrame &frame, const dealii::Tensor<1, 3> &rotation);
  } // namespace Shell
} // namespace meshfrac

#endif
