#ifndef meshfrac_efg_solid_nodal_stabilisation_h
#define meshfrac_efg_solid_nodal_stabilisation_h

#include <deal.II/base/tensor.h>
#include <meshfrac/efg/particle_set.h>
#include <meshfrac/efg/shape_table.h>
#include <meshfrac/efg_solid/particle_coefficients.h>
#include <meshfrac/time_integration/explicit_system.h>
#include <vector>

namespace meshfrac
{
  namespace EFGSolid
  {
    /**
     * The stabilisation of nodal integration (EFG/Stabilisation factor): a
     * penalty on the non-affine part of the coefficients of the nearest
     * particles of each support, which linear fields and rigid motions do
     * not feel. Its energy at a point X of volume V is
     *
     *   alpha M V sum_J |z_J|^2 / m,
     *
     * with z_J = u_J - u_h(X) - (F - I)(X_J - X) the deviation of
     * coefficient u_J from the linear fit, m = sum_J |X_J - X|^2 and alpha M
     * the penalty modulus (the factor times rho0 c_d^2), the sums over the
     * EFG/Stabilisation neighbours nearest particles of the support (0:
     * all).
     *
     * Per step the system calls gather() at every point (the deformation
     * gradient and, in the same pass, the deviation sums), scatter() at
     * every point after the material update, and add_diagonal_force() once.
     *
     * Cracks: the sums run over the entries of the point's shape functions,
     * which the visibility cuts, so the fit of a point next to a crack uses
     * only the particles it sees and no stabilisation stiffness acts across
     * a crack facet. After the shape functions have changed
     * (ShapeTable::update()) reinit() rebuilds the whole state; a failed
     * point (deactivate()) has no stabilisation.
     */
    class NodalStabilisation
    {
    public:
      /**
       * Set up the stabilisation with the penalty modulus @p modulus (alpha
       * M) at the points of @p cells (one per owned particle of
       * @p particles), the sums over the @p neighbours nearest particles:
       * orders the entries of every point by distance
       * (ShapeTable::put_nearest_entries_first()), then the constant sums of
       * the linear fit of every point and the diagonal of the force. The
       * three arguments must outlive this object. Collective.
       */
      NodalStabilisation(EFG::ShapeTable<3>         &cells,
                         const EFG::ParticleSet<3>  &particles,
                         const ParticleCoefficients &coefficients,
                         double                      modulus,
                         unsigned int                neighbours);

      /**
       * Rebuild the state from the current shape functions (after
       * ShapeTable::update(), which may move the entries of every point):
       * the nearest entries first again, the index of the entries, the
       * fits of all points, with a zero coefficient for the points that are
       * not @p active, and the diagonal. A point whose entries did not
       * change gets bitwise the same fit (the reordering keeps an ordered
       * point as it is). Collective.
       */
      void
      reinit(const std::vector<bool> &active);

      /**
       * Point @p q has no stabilisation from now on (a failed point): its
       * coefficient is zero at once; the diagonal follows at the next
       * assemble_diagonal() (collective: it reaches the particles of other
       * ranks), which must come before the next force computation.
       */
      void
      deactivate(unsigned int q);

      /// The diagonal from the points' current coefficients. Collective.
      void
      assemble_diagonal();

      /**
       * The deformation gradient of point @p q from the ghosted displacement
       * @p u and, in the same pass, the sums of the deviations z_J of the
       * stabilisation (kept for scatter()).
       */
      dealii::Tensor<2, 3>
      gather(unsigned int q, const TimeIntegration::DistributedVector &u);

      /**
       * Add P Grad N JxW and the stabilisation force (without its diagonal)
       * of point @p q to @p internal_force; @p P is the first Piola-Kirchhoff
       * stress and @p F the deformation gradient of gather() at the point.
       */
      void
      scatter(unsigned int                        q,
              const dealii::Tensor<2, 3>         &P,
              const dealii::Tensor<2, 3>         &F,
              TimeIntegration::DistributedVector &internal_force) const;

      /// Add the diagonal part of the stabilisation force, c u_K summed over
      /// the points, with the ghosted displacement @p u to the owned
      /// particles' entries of @p internal_force.
      void
      add_diagonal_force(
        const TimeIntegration::DistributedVector &u,
        TimeIntegration::DistributedVector       &internal_force) const;

      /**
       * The stabilisation energy of this rank's points at the ghosted
       * displacement @p u, from its definition (the class documentation):
       * the sum over the points of alpha M V sum_J |z_J|^2 / m.
       */
      double
      energy(const TimeIntegration::DistributedVector &u) const;

      /// The stabilisation energy of point @p q alone at the ghosted
      /// displacement @p u (a term of energy()).
      double
      point_energy(unsigned int                              q,
                   const TimeIntegration::DistributedVector &u) const;

    private:
      /// Per point: the linear fit data of the stabilisation.
      struct LinearFit
      {
        /// The sums run over the first n_fit entries (the nearest
        /// particles, EFG/Stabilisation neighbours).
        unsigned int n_fit = 0;
        /// sum_J dX_J and sum_J dX_J (x) dX_J (constant).
        dealii::Tensor<1, 3> s1;
        dealii::Tensor<2, 3> s2;
        /// 2 alpha M V / sum_J |dX_J|^2.
        double coefficient = 0;
        /// Of the current step: u_h(X), Z = sum_J z_J, S = sum z_J (x) dX_J.
        dealii::Tensor<1, 3> u_h, Z;
        dealii::Tensor<2, 3> S;
      };

      /// Fill entry_particle and entry_dof.
      void
      index_entries();

      /// Per point the constant sums of its fit and its coefficient c (zero
      /// if the point is not @p active).
      void
      initialize_fits(const std::vector<bool> &active);

      EFG::ShapeTable<3>         &cells;
      const EFG::ParticleSet<3>  &particles;
      const ParticleCoefficients &coefficients;
      /// The penalty modulus alpha M.
      const double modulus;
      /// EFG/Stabilisation neighbours (0: the whole support).
      const unsigned int     neighbours;
      std::vector<LinearFit> fit;
      /// Per entry: the local particle and its vector element (component 0).
      std::vector<unsigned int> entry_particle, entry_dof;
      /// Per particle: the sum of the stabilisation coefficients c of the
      /// points whose support holds it (the diagonal of the force).
      TimeIntegration::DistributedVector diagonal;
    };
  } // namespace EFGSolid
} // namespace meshfrac

#endif
