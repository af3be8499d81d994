#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <deal.II/base/symmetric_tensor.h>
#include <meshfrac/efg/mls.h>

namespace meshfrac
{
  namespace EFG
  {
    using namespace dealii;

    namespace
    {
      /**
       * Weight w(|T (x - X)| / r) and its gradient with respect to the
       * evaluation point x: w'(s) / s T^2 (x - X) / r^2 (T symmetric).
       */
      template <int dim>
      double
      weight(const Point<dim>              &x,
             const Point<dim>              &particle,
             const double                   radius,
             const SymmetricTensor<2, dim> &stretch,
             Tensor<1, dim>                &gradient)
      {
        const Tensor<1, dim> d = stretch * (x - particle);
        const double         s = d.norm() / radius;
        gradient = (quartic_spline_derivative_over_s(s) / (radius * radius)) *
                   (stretch * d);
        return quartic_spline(s);
      }
    } // namespace



    template <int dim>
    bool
    compute_mls(const Point<dim>              &x,
                const unsigned int             n,
                const unsigned int            *index,
                const Point<dim>              *positions,
                const double                  *radii,
                const SymmetricTensor<2, dim> *stretches,
                const double                   radius_scale,
                const double                   threshold,
                double                        *values,
                Tensor<1, dim>                *gradients,
                double                        &rcond)
    {
      using Vector = Eigen::Matrix<double, dim + 1, 1>;
      using Matrix = Eigen::Matrix<double, dim + 1, dim + 1>;
      rcond        = 0;
      if (n < dim + 1)
        return false;

      double rho = 0;
      for (unsigned int k = 0; k < n; ++k)
        rho = std::max(rho, radii[index[k]]);
      rho *= radius_scale;

      const auto basis = [&](const unsigned int k) {
        Vector p;
        p[0] = 1;
        for (unsigned int d = 0; d < dim; ++d)
          p[d + 1] = (positions[index[k]][d] - x[d]) / rho;
        return p;
      };

      Matrix                  A = Matrix::Zero();
      std::array<Matrix, dim> dA;
      for (auto &m : dA)
        m.setZero();
      for (unsigned int k = 0; k < n; ++k)
        {
          Tensor<1, dim> dw;
          const double   w  = weight(x,
                                  positions[index[k]],
                                  radius_scale * radii[index[k]],
                                  stretches[index[k]],
                                  dw);
          const Vector   p  = basis(k);
          const Matrix   pp = p * p.transpose();
          A += w * pp;
          for (unsigned int d = 0; d < dim; ++d)
            dA[d] += dw[d] * pp;
        }

      const Eigen::LLT<Matrix> llt(A);
      if (llt.info() != Eigen::Success)
        return false;
      rcond = llt.rcond();
      if (!(rcond >= threshold))
        return false;

      // gamma = A^-1 p(x), p(x) = e_0; gamma_,d = A^-1 (p_,d - A_,d gamma).
      const Vector            gamma = llt.solve(Vector::Unit(0));
      std::array<Vector, dim> dgamma;
      for (unsigned int d = 0; d < dim; ++d)
        dgamma[d] = llt.solve(Vector::Unit(d + 1) / rho - dA[d] * gamma);

      for (unsigned int k = 0; k < n; ++k)
        {
          Tensor<1, dim> dw;
          const double   w  = weight(x,
                                  positions[index[k]],
                                  radius_scale * radii[index[k]],
                                  stretches[index[k]],
                                  dw);
          const Vector   p  = basis(k);
          const double   gp = gamma.dot(p);
          values[k]         = w * gp;
          for (unsigned int d = 0; d < dim; ++d)
            gradients[k][d] = dw[d] * gp + w * dgamma[d].dot(p);
        }
      return true;
    }



    template <int dim>
    void
    compute_shepard(const Point<dim>              &x,
                    const unsigned int             n,
                    const unsigned int            *index,
                    const Point<dim>              *positions,
                    const double                  *radii,
                    const SymmetricTensor<2, dim> *stretches,
                    const double                   radius_scale,
                    double                        *values,
                    Tensor<1, dim>                *gradients)
    {
      double         sum = 0;
      Tensor<1, dim> dsum;
      for (unsigned int k = 0; k < n; ++k)
        {
          values[k] = weight(x,
                             positions[index[k]],
                             radius_scale * radii[index[k]],
                             stretches[index[k]],
                             gradients[k]);
          sum += values[k];
          dsum += gradients[k];
        }
      for (unsigned int k = 0; k < n; ++k)
        {
          gradients[k] = (gradients[k] * sum - values[k] * dsum) / (sum * sum);
          values[k] /= sum;
        }
    }



    template bool
    compute_mls<3>(const Point<3> &,
                   unsigned int,
                   const unsigned int *,
                   const Point<3> *,
                   const double *,
                   const SymmetricTensor<2, 3> *,
                   double,
                   double,
                   double *,
                   Tensor<1, 3> *,
                   double &);
    template void
    compute_shepard<3>(const Point<3> &,
                       unsigned int,
                       const unsigned int *,
                       const Point<3> *,
                       const double *,
                       const SymmetricTensor<2, 3> *,
                       double,
                       double *,
                       Tensor<1, 3> *);
  } // namespace EFG
} // namespace meshfrac
