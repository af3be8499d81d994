#include <meshfrac/shell/element_matrices.h>
#include <meshfrac/shell/mitc4_shear.h>

namespace meshfrac
{
  namespace Shell
  {
    using namespace dealii;

    namespace
    {
      /// Natural coordinate in [-1, 1] of the unit-cell coordinate @p xi.
      double
      natural(const double xi)
      {
        return 2 * xi - 1;
      }
    } // namespace



    ShellElement::PerDof<SymmetricTensor<2, 3>>
    local_strains(const ShellElement &element,
                  const double        r,
                  const double        s,
                  const double        t)
    {
      auto               strains = mitc4_covariant_strains(element, r, s, t);
      const Tensor<2, 3> T       = element.covariant_to_local(r, s, t);
      for (auto &strain : strains)
        strain = ShellElement::to_local(T, strain);
      return strains;
    }



    Quadrature<3>
    shell_quadrature(const unsigned int n_thickness_points)
    {
      return Quadrature<3>(QGauss<2>(2), QGauss<1>(n_thickness_points));
    }



    namespace
    {
      /// The natural coordinates (r, s, t) and the volume weight |det J| w
      /// of the point @p q of @p quadrature.
      std::pair<Point<3>, double>
      natural_point(const ShellElement  &element,
                    const Quadrature<3> &quadrature,
                    const unsigned int   q)
      {
        const Point<3> &xi = quadrature.point(q);
        const Point<3>  rst(natural(xi[0]), natural(xi[1]), natural(xi[2]));
        // 8: the volume of [-1, 1]^3 over that of the unit cube.
        return {rst,
                std::abs(
                  determinant(element.jacobian(rst[0], rst[1], rst[2]))) *
                  8 * quadrature.weight(q)};
      }
    } // namespace



    double
    element_volume(const ShellElement &element,
                   const unsigned int  n_thickness_points)
    {
      const Quadrature<3> quadrature = shell_quadrature(n_thickness_points);
      double              volume     = 0;
      for (unsigned int q = 0; q < quadrature.size(); ++q)
        volume += natural_point(element, quadrature, q).second;
      return volume;
    }



    FullMatrix<double>
    element_stiffness(const ShellElement          &element,
                      const SymmetricTensor<4, 3> &C,
                      const unsigned int           n_thickness_points)
    {
      constexpr unsigned int n = ShellElement::n_dofs;
      FullMatrix<double>     K(n, n);
      const Quadrature<3>    quadrature = shell_quadrature(n_thickness_points);
      for (unsigned int q = 0; q < quadrature.size(); ++q)
        {
          const auto [rst, dV] = natural_point(element, quadrature, q);
          const auto eps       = local_strains(element, rst[0], rst[1], rst[2]);
          ShellElement::PerDof<SymmetricTensor<2, 3>> stress;
          for (unsigned int k = 0; k < n; ++k)
            stress[k] = C * eps[k];
          for (unsigned int k = 0; k < n; ++k)
            for (unsigned int l = 0; l <= k; ++l)
              K(k, l) += (stress[k] * eps[l]) * dV;
        }
      for (unsigned int k = 0; k < n; ++k)
        for (unsigned int l = k + 1; l < n; ++l)
          K(k, l) = K(l, k);
      return K;
    }



    Vector<double>
    element_surface_load(const ShellElement &element, const SurfaceLoad &load)
    {
      Vector<double>  f(ShellElement::n_dofs);
      const QGauss<2> quadrature(2);
      for (unsigned int q = 0; q < quadrature.size(); ++q)
        {
          const double r      = natural(quadrature.point(q)[0]),
                       s      = natural(quadrature.point(q)[1]);
          Tensor<1, 3> normal = element.surface_normal(r, s);
          // 4: the area of [-1, 1]^2 over that of the unit square.
          const double dA = normal.norm() * 4 * quadrature.weight(q);
          normal /= normal.norm();
          if (normal * element.director(r, s) < 0)
            normal = -normal;
          const Tensor<1, 3> value = load(element.position(r, s, 0), normal);
          const auto         u     = element.displacements(r, s, 0);
          for (unsigned int k = 0; k < ShellElement::n_dofs; ++k)
            f[k] += (u[k] * value) * dA;
        }
      return f;
    }
  } // namespace Shell
} // namespace meshfrac
