#ifndef meshfrac_shell_shell_element_h
#define meshfrac_shell_shell_element_h

#include <array>
#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <meshfrac/shell/director_frame.h>

namespace meshfrac
{
  namespace Shell
  {
    /**
     * Kinematics of the bilinear 4-node degenerated-continuum
     * (Ahmad-Irons-Zienkiewicz) shell element in natural coordinates
     * (r, s) in [-1, 1]^2 on the mid-surface and t in [-1, 1] through the
     * thickness:
     *
     *   x(r, s, t) = sum_a N_a(r, s) (X_a + t h_a / 2 V_a),
     *   u(r, s, t) = sum_a N_a(r, s) (u_a + t h_a / 2 (-alpha_a v2_a
     *                                                  + beta_a v1_a)),
     *
     * with the nodal positions X_a, directors V_a (DirectorFrame) and
     * thicknesses h_a. Nodes are numbered as deal.II's vertices of a
     * quadrilateral (lexicographic: (-1,-1), (1,-1), (-1,1), (1,1)); the
     * element's degrees of freedom are numbered k = 5 a + c, c = 0, 1, 2
     * the translations along x, y, z and c = 3, 4 the rotations alpha, beta.
     * Everything is linear in the degrees of freedom, so each function
     * returns one entry per degree of freedom (the field of a unit value of
     * it).
     */
    class ShellElement
    {
    public:
      /// Number of nodes.
      static constexpr unsigned int n_nodes       = 4;
      /// Degrees of freedom per node: three translations, two rotations.
      static constexpr unsigned int dofs_per_node = 5;
      /// Number of degrees of freedom of the element.
      static constexpr unsigned int n_dofs        = n_nodes * dofs_per_node;

      /// One entry per element degree of freedom.
      template <typename T>
      using PerDof = std::array<T, n_dofs>;

      /// The element with the nodal positions X_a @p positions [m], the
      /// frames @p frames of the directors V_a and the thicknesses h_a
      /// @p thicknesses [m].
      ShellElement(const std::array<dealii::Point<3>, n_nodes> &positions,
                   const std::array<DirectorFrame, n_nodes>    &frames,
                   const std::array<double, n_nodes>           &thicknesses);

      /// The bilinear shape functions N_a(r, s).
      static std::array<double, n_nodes>
      shape_values(double r, double s);

      /**
       * The mid-surface normal g_r x g_s (not normalised; its length is the
       * area element dA / (dr ds)) at (r, s) of the bilinear surface through
       * @p positions.
       */
      static dealii::Tensor<1, 3>
      surface_normal(const std::array<dealii::Point<3>, n_nodes> &positions,
                     double                                       r,
                     double                                       s);

      /// surface_normal() of this element's mid-surface.
      dealii::Tensor<1, 3>
      surface_normal(double r, double s) const
      {
        return surface_normal(positions, r, s);
      }

      /// The point x(r, s, t).
      dealii::Point<3>
      position(double r, double s, double t) const;

      /**
       * The Jacobian J = [g_r g_s g_t] (columns: the covariant base vectors
       * dx/dr, dx/ds, dx/dt) at (r, s, t).
       */
      dealii::Tensor<2, 3>
      jacobian(double r, double s, double t) const;

      /// The interpolated (not normalised) director sum_a N_a V_a at (r, s).
      dealii::Tensor<1, 3>
      director(double r, double s) const;

      /// The displacement u(r, s, t) of each degree of freedom.
      PerDof<dealii::Tensor<1, 3>>
      displacements(double r, double s, double t) const;

      /**
       * The natural derivatives D[m][i] = du_m/dr_i (r_i = r, s, t) of the
       * displacement of each degree of freedom; D J^{-1} is the gradient in
       * space.
       */
      PerDof<dealii::Tensor<2, 3>>
      displacement_derivatives(double r, double s, double t) const;

      /**
       * The covariant components eps_ij = (g_i . du/dr_j + g_j . du/dr_i)/2
       * of the linear strain of each degree of freedom at (r, s, t), from
       * the displacement interpolation (no assumed strains).
       */
      PerDof<dealii::SymmetricTensor<2, 3>>
      covariant_strains(double r, double s, double t) const;

      /**
       * The rows of the local Cartesian frame (e_1, e_2, e_3) at (r, s, t):
       * e_3 along g_t (the director: plane stress sigma_33 = 0 acts along
       * it), e_1 along the part of g_r normal to e_3, e_2 = e_3 x e_1.
       */
      dealii::Tensor<2, 3>
      local_frame(double r, double s, double t) const;

      /**
       * The matrix T with T[a][i] = g^i . e_a (g^i the contravariant base
       * vectors, e_a the rows of local_frame()) at (r, s, t): the Cartesian
       * components in the local frame of a tensor with covariant components
       * eps_ij are to_local(T, eps) = T eps T^T.
       */
      dealii::Tensor<2, 3>
      covariant_to_local(double r, double s, double t) const;

      /**
       * Add to @p forces the virtual work of the stress vectors P_i
       * (columns of @p stress_vectors: P[m][i] is component m of the vector
       * conjugate to the base vector g_i = dx/dr_i) at (r, s, t) for a unit
       * value of each degree of freedom: f_k += sum_i P_i . dg_i/dq_k, where
       * dg_i/dq_k is column i of displacement_derivatives()[k] (the
       * variation of the base vectors of this element's configuration).
       * With P_i = sum_j S^ij g_j dV this is the internal force of the
       * contravariant stress S^ij; the same in fewer operations than
       * forming the derivatives.
       */
      void
      add_virtual_work(double                      r,
                       double                      s,
                       double                      t,
                       const dealii::Tensor<2, 3> &stress_vectors,
                       PerDof<double>             &forces) const;

      /// T @p covariant T^T (see covariant_to_local()).
      static dealii::SymmetricTensor<2, 3>
      to_local(const dealii::Tensor<2, 3>          &T,
               const dealii::SymmetricTensor<2, 3> &covariant);

    private:
      /**
       * The displacement at t = 1 of a unit value of dof @p c of node
       * @p a from the fibre's rotation: -h_a/2 v2_a (alpha), h_a/2 v1_a
       * (beta), 0 for the translations.
       */
      dealii::Tensor<1, 3>
      fibre_motion(unsigned int a, unsigned int c) const;

      std::array<dealii::Point<3>, n_nodes> positions;
      std::array<DirectorFrame, n_nodes>    frames;
      std::array<double, n_nodes>           half_thicknesses;
    };
  } // namespace Shell
} // namespace meshfrac

#endif
