#include <meshfrac/shell/shell_element.h>

namespace meshfrac
{
  namespace Shell
  {
    using namespace dealii;

    namespace
    {
      /// Natural coordinates of the nodes (deal.II's vertex order).
      constexpr std::array<double, ShellElement::n_nodes> node_r = {
        {-1, 1, -1, 1}};
      constexpr std::array<double, ShellElement::n_nodes> node_s = {
        {-1, -1, 1, 1}};

      /// dN_a/dr and dN_a/ds at (r, s).
      std::array<Tensor<1, 2>, ShellElement::n_nodes>
      shape_gradients(const double r, const double s)
      {
        std::array<Tensor<1, 2>, ShellElement::n_nodes> gradients;
        for (unsigned int a = 0; a < ShellElement::n_nodes; ++a)
          {
            gradients[a][0] = 0.25 * node_r[a] * (1 + node_s[a] * s);
            gradients[a][1] = 0.25 * node_s[a] * (1 + node_r[a] * r);
          }
        return gradients;
      }
    } // namespace



    ShellElement::ShellElement(const std::array<Point<3>, n_nodes> &positions,
                               const std::array<DirectorFrame, n_nodes> &frames,
                               const std::array<double, n_nodes> &thicknesses)
      : positions(positions)
      , frames(frames)
    {
      for (unsigned int a = 0; a < n_nodes; ++a)
        half_thicknesses[a] = 0.5 * thicknesses[a];
    }



    std::array<double, ShellElement::n_nodes>
    ShellElement::shape_values(const double r, const double s)
    {
      std::array<double, n_nodes> values;
      for (unsigned int a = 0; a < n_nodes; ++a)
        values[a] = 0.25 * (1 + node_r[a] * r) * (1 + node_s[a] * s);
      return values;
    }



    Tensor<1, 3>
    ShellElement::surface_normal(const std::array<Point<3>, n_nodes> &positions,
                                 const double                         r,
                                 const double                         s)
    {
      const auto   dN = shape_gradients(r, s);
      Tensor<1, 3> gr, gs;
      for (unsigned int a = 0; a < n_nodes; ++a)
        {
          gr += dN[a][0] * positions[a];
          gs += dN[a][1] * positions[a];
        }
      return cross_product_3d(gr, gs);
    }



    Point<3>
    ShellElement::position(const double r, const double s, const double t) const
    {
      const auto N = shape_values(r, s);
      Point<3>   x;
      for (unsigned int a = 0; a < n_nodes; ++a)
        x +=
          N[a] * (positions[a] + t * half_thicknesses[a] * frames[a].director);
      return x;
    }



    Tensor<2, 3>
    ShellElement::jacobian(const double r, const double s, const double t) const
    {
      const auto   N  = shape_values(r, s);
      const auto   dN = shape_gradients(r, s);
      Tensor<2, 3> J;
      for (unsigned int a = 0; a < n_nodes; ++a)
        {
          const Tensor<1, 3> fibre = half_thicknesses[a] * frames[a].director;
          const Tensor<1, 3> x     = positions[a] + t * fibre;
          for (unsigned int m = 0; m < 3; ++m)
            {
              J[m][0] += dN[a][0] * x[m];
              J[m][1] += dN[a][1] * x[m];
              J[m][2] += N[a] * fibre[m];
            }
        }
      return J;
    }



    Tensor<1, 3>
    ShellElement::director(const double r, const double s) const
    {
      const auto   N = shape_values(r, s);
      Tensor<1, 3> V;
      for (unsigned int a = 0; a < n_nodes; ++a)
        V += N[a] * frames[a].director;
      return V;
    }



    Tensor<1, 3>
    ShellElement::fibre_motion(const unsigned int a, const unsigned int c) const
    {
      Tensor<1, 3> w;
      if (c == 3)
        w = -half_thicknesses[a] * frames[a].v2;
      else if (c == 4)
        w = half_thicknesses[a] * frames[a].v1;
      return w;
    }



    ShellElement::PerDof<Tensor<1, 3>>
    ShellElement::displacements(const double r,
                                const double s,
                                const double t) const
    {
      const auto           N = shape_values(r, s);
      PerDof<Tensor<1, 3>> u;
      for (unsigned int a = 0; a < n_nodes; ++a)
        for (unsigned int c = 0; c < dofs_per_node; ++c)
          {
            u[a * dofs_per_node + c] = N[a] * t * fibre_motion(a, c);
            if (c < 3)
              u[a * dofs_per_node + c][c] = N[a];
          }
      return u;
    }



    ShellElement::PerDof<Tensor<2, 3>>
    ShellElement::displacement_derivatives(const double r,
                                           const double s,
                                           const double t) const
    {
      const auto           N  = shape_values(r, s);
      const auto           dN = shape_gradients(r, s);
      PerDof<Tensor<2, 3>> D;
      for (unsigned int a = 0; a < n_nodes; ++a)
        for (unsigned int c = 0; c < dofs_per_node; ++c)
          {
            // The nodal motion at (r, s, t): e_c for a translation, t w for
            // a rotation; its t-derivative: 0 or w.
            const Tensor<1, 3> w      = fibre_motion(a, c);
            Tensor<1, 3>       motion = t * w;
            if (c < 3)
              motion[c] = 1;
            Tensor<2, 3> &Dk = D[a * dofs_per_node + c];
            for (unsigned int m = 0; m < 3; ++m)
              {
                Dk[m][0] = dN[a][0] * motion[m];
                Dk[m][1] = dN[a][1] * motion[m];
                Dk[m][2] = N[a] * w[m];
              }
          }
      return D;
    }



    void
    ShellElement::add_virtual_work(const double        r,
                                   const double        s,
                                   const double        t,
                                   const Tensor<2, 3> &stress_vectors,
                                   PerDof<double>     &forces) const
    {
      const auto N  = shape_values(r, s);
      const auto dN = shape_gradients(r, s);
      for (unsigned int a = 0; a < n_nodes; ++a)
        {
          // The work per unit translation (in-plane base vectors) and per
          // unit fibre motion (the fibre enters g_r, g_s times t and g_t).
          Tensor<1, 3> translation, fibre;
          for (unsigned int m = 0; m < 3; ++m)
            {
              translation[m] = dN[a][0] * stress_vectors[m][0] +
                               dN[a][1] * stress_vectors[m][1];
              fibre[m] = t * translation[m] + N[a] * stress_vectors[m][2];
            }
          for (unsigned int c = 0; c < 3; ++c)
            forces[a * dofs_per_node + c] += translation[c];
          // fibre_motion(): -h_a/2 v2 for alpha, h_a/2 v1 for beta.
          forces[a * dofs_per_node + 3] -=
            half_thicknesses[a] * (fibre * frames[a].v2);
          forces[a * dofs_per_node + 4] +=
            half_thicknesses[a] * (fibre * frames[a].v1);
        }
    }



    ShellElement::PerDof<SymmetricTensor<2, 3>>
    ShellElement::covariant_strains(const double r,
                                    const double s,
                                    const double t) const
    {
      const Tensor<2, 3>            J = jacobian(r, s, t);
      const auto                    D = displacement_derivatives(r, s, t);
      PerDof<SymmetricTensor<2, 3>> strains;
      for (unsigned int k = 0; k < n_dofs; ++k)
        strains[k] = symmetrize(transpose(J) * D[k]);
      return strains;
    }



    Tensor<2, 3>
    ShellElement::local_frame(const double r,
                              const double s,
                              const double t) const
    {
      const Tensor<2, 3> J = jacobian(r, s, t);
      Tensor<1, 3>       gr, gt;
      for (unsigned int m = 0; m < 3; ++m)
        {
          gr[m] = J[m][0];
          gt[m] = J[m][2];
        }
      const Tensor<1, 3> e3 = gt / gt.norm();
      Tensor<1, 3>       e1 = gr - (gr * e3) * e3;
      e1 /= e1.norm();
      const Tensor<1, 3> e2 = cross_product_3d(e3, e1);
      Tensor<2, 3>       frame;
      frame[0] = e1;
      frame[1] = e2;
      frame[2] = e3;
      return frame;
    }



    Tensor<2, 3>
    ShellElement::covariant_to_local(const double r,
                                     const double s,
                                     const double t) const
    {
      // The rows of J^{-1} are the contravariant base vectors g^i, so
      // T[a][i] = e_a . g^i = (E J^{-T})[a][i] with the rows e_a of E.
      return local_frame(r, s, t) * transpose(invert(jacobian(r, s, t)));
    }



    SymmetricTensor<2, 3>
    ShellElement::to_local(const Tensor<2, 3>          &T,
                           const SymmetricTensor<2, 3> &covariant)
    {
      return symmetrize(T * static_cast<Tensor<2, 3>>(covariant) *
                        transpose(T));
    }
  } // namespace Shell
} // namespace meshfrac
