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



    std::vector<SurfacePoint>
    surface_points(const ShellElement &element)
    {
      std::vector<SurfacePoint> points;
      const QGauss<2>           quadrature(2);
      for (unsigned int q = 0; q < quadrature.size(); ++q)
        {
          const double r      = natural(quadrature.point(q)[0]),
                       s      = natural(quadrature.point(q)[1]);
          Tensor<1, 3> normal = element.surface_normal(r, s);
          // 4: the area of [-1, 1]^2 over that of the unit square.
          const double area = normal.norm() * 4 * quadrature.weight(q);
          normal /= normal.norm();
          if (normal * element.director(r, s) < 0)
            normal = -normal;
          points.push_back({element.position(r, s, 0),
                            normal,
                            area,
                            element.displacements(r, s, 0)});
        }
      return points;
    }



    Vector<double>
    element_surface_load(const ShellElement &element, const SurfaceLoad &load)
    {
      Vector<double> f(ShellElement::n_dofs);
      for (const SurfacePoint &point : surface_points(element))
        {
          const Tensor<1, 3> value = load(point.position, point.normal);
          for (unsigned int k = 0; k < ShellElement::n_dofs; ++k)
            f[k] += (point.displacements[k] * value) * point.area;
        }
      return f;
    }



    Vector<double>
    element_lumped_mass(const ShellElement &element,
                        const double        density,
                        const unsigned int  n_thickness_points)
    {
      Vector<double>      mass(ShellElement::n_dofs);
      const Quadrature<3> quadrature = shell_quadrature(n_thickness_points);
      for (unsigned int q = 0; q < quadrature.size(); ++q)
        {
          const auto [rst, dV] = natural_point(element, quadrature, q);
          const auto u         = element.displacements(rst[0], rst[1], rst[2]);
          // Diagonal of the consistent mass, row-summed over the nodes: the
          // translations of node a have |u| = N_a (partition of unity), a
          // rotation moves the fibre by N_a t h_a / 2.
          const auto N = ShellElement::shape_values(rst[0], rst[1]);
          for (unsigned int a = 0; a < ShellElement::n_nodes; ++a)
            for (unsigned int c = 0; c < ShellElement::dofs_per_node; ++c)
              {
                const unsigned int k = a * ShellElement::dofs_per_node + c;
                mass[k] +=
                  density * dV * (c < 3 ? N[a] : u[k].norm_square() / N[a]);
              }
        }
      return mass;
    }



    Tensor<2, 3>
    displacement_gradient(const ShellElement  &element,
                          const ElementValues &values,
                          const double         r,
                          const double         s,
                          const double         t)
    {
      const auto   D = element.displacement_derivatives(r, s, t);
      Tensor<2, 3> natural;
      for (unsigned int k = 0; k < ShellElement::n_dofs; ++k)
        natural += values[k] * D[k];
      return natural * invert(element.jacobian(r, s, t));
    }



    SymmetricTensor<2, 3>
    local_strain(const ShellElement  &element,
                 const ElementValues &values,
                 const double         r,
                 const double         s,
                 const double         t)
    {
      const auto            eps = local_strains(element, r, s, t);
      SymmetricTensor<2, 3> strain;
      for (unsigned int k = 0; k < ShellElement::n_dofs; ++k)
        strain += values[k] * eps[k];
      return strain;
    }
  } // namespace Shell
} // namespace meshfrac
