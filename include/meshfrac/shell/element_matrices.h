#ifndef meshfrac_shell_element_matrices_h
#define meshfrac_shell_element_matrices_h

#include <deal.II/base/point.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>
#include <functional>
#include <meshfrac/shell/shell_element.h>
#include <vector>

namespace meshfrac
{
  namespace Shell
  {
    /**
     * A load per unit mid-surface area q(x, n) at the mid-surface point x
     * with unit normal n (oriented along the directors): e.g. a pressure p
     * pushing along the directors is q = p n, gravity q = -g rho h e_z.
     */
    using SurfaceLoad =
      std::function<dealii::Tensor<1, 3>(const dealii::Point<3> &,
                                         const dealii::Tensor<1, 3> &)>;

    /**
     * The Cartesian components in the local frame of @p element at
     * (r, s, t) of the MITC4 strain of each degree of freedom
     * (mitc4_covariant_strains() transformed by
     * ShellElement::covariant_to_local()).
     */
    ShellElement::PerDof<dealii::SymmetricTensor<2, 3>>
    local_strains(const ShellElement &element, double r, double s, double t);

    /**
     * The through-thickness quadrature points of a shell section: the
     * in-plane 2 x 2 Gauss rule times @p n_thickness_points Gauss points in
     * t (at least 2 for bending; the material models integrate at each).
     */
    dealii::Quadrature<3>
    shell_quadrature(unsigned int n_thickness_points);

    /**
     * The stiffness matrix K_kl = int eps_k : C : eps_l dV of @p element
     * with the local plane-stress stiffness @p C (plane_stress_elasticity())
     * and the MITC4 strains, integrated by shell_quadrature(); dV =
     * |det J| dr ds dt. Rows and columns in ShellElement's dof order.
     */
    dealii::FullMatrix<double>
    element_stiffness(const ShellElement                  &element,
                      const dealii::SymmetricTensor<4, 3> &C,
                      unsigned int                         n_thickness_points);

    /// The volume int |det J| dr ds dt of @p element, integrated like
    /// element_stiffness().
    double
    element_volume(const ShellElement &element,
                   unsigned int        n_thickness_points);

    /// A mid-surface integration point of a shell element.
    struct SurfacePoint
    {
      /// The point on the mid-surface [m].
      dealii::Point<3> position;
      /// Unit normal, oriented along the directors.
      dealii::Tensor<1, 3> normal;
      /// Area weight |g_r x g_s| w.
      double area;
      /// The displacement of each degree of freedom there.
      ShellElement::PerDof<dealii::Tensor<1, 3>> displacements;
    };

    /// The 2 x 2 Gauss points of @p element's mid-surface (t = 0).
    std::vector<SurfacePoint>
    surface_points(const ShellElement &element);

    /**
     * The consistent nodal forces f_k = int_A u_k . q dA of the mid-surface
     * load @p load (2 x 2 Gauss points on the mid-surface t = 0, dA =
     * |g_r x g_s| dr ds).
     */
    dealii::Vector<double>
    element_surface_load(const ShellElement &element, const SurfaceLoad &load);

    /**
     * The row-sum lumped (diagonal) mass of @p element with density
     * @p density: int rho N_a dV for the translations of node a, and the
     * rotary inertia int rho N_a (t h_a / 2)^2 dV (rho h^3 / 12 per unit
     * area on a flat element) for its two rotations, integrated like
     * element_stiffness().
     */
    dealii::Vector<double>
    element_lumped_mass(const ShellElement &element,
                        double              density,
                        unsigned int        n_thickness_points);

    /// The values of the element degrees of freedom (ShellElement's order).
    using ElementValues = ShellElement::PerDof<double>;

    /**
     * The displacement gradient Grad u at (r, s, t) of @p element for the
     * degree-of-freedom values @p values (t = 0: the mid-surface).
     */
    dealii::Tensor<2, 3>
    displacement_gradient(const ShellElement  &element,
                          const ElementValues &values,
                          double               r,
                          double               s,
                          double               t);

    /**
     * The MITC4 strain in the local frame (local_strains()) at (r, s, t) of
     * @p element for the degree-of-freedom values @p values.
     */
    dealii::SymmetricTensor<2, 3>
    local_strain(const ShellElement  &element,
                 const ElementValues &values,
                 double               r,
                 double               s,
                 double               t);
  } // namespace Shell
} // namespace meshfrac

#endif
