#ifndef meshfrac_solvers_shell_explicit_system_h
#define meshfrac_solvers_shell_explicit_system_h

#include <deal.II/base/point.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/lac/full_matrix.h>
#include <functional>
#include <meshfrac/shell/element_matrices.h>
#include <meshfrac/shell/shell_model.h>
#include <meshfrac/solvers/explicit_system.h>
#include <vector>

namespace meshfrac
{
  namespace Solvers
  {
    /**
     * The Reissner-Mindlin shell (MITC4 elements, Shell::ShellModel) as an
     * ExplicitSystem for CentralDifference, with linear kinematics:
     *
     *  - dofs of FESystem(FE_Q<2,3>(1)^5) (u_x, u_y, u_z, alpha, beta per
     *    vertex) on a parallel::shared::Triangulation<2,3> (each rank owns
     *    the dofs and cells of its subdomain) or a serial one;
     *  - lumped mass: the row-sum translational mass and the rotary inertia
     *    rho h^3/12 per unit area (Shell::element_lumped_mass()), unscaled;
     *  - internal force f_int = K u, cell by cell with the element stiffness
     *    matrices (Shell::element_stiffness(), 2 x 2 x n thickness points);
     *  - external force: a dead pressure p(x, t) per unit mid-surface area
     *    along the reference normal (oriented with the directors), consistent
     *    nodal forces;
     *  - constraints: chosen displacement components held at zero;
     *  - stable time step: 2 / max_e omega_e, the largest eigenfrequency of
     *    each element with its share of the lumped mass (an upper bound of
     *    the assembled system's, so it covers the in-plane, bending,
     *    transverse-shear and rotary modes);
     *  - erosion: erode() removes a cell's stiffness and its share of the
     *    pressure; its mass stays.
     */
    class ShellExplicitSystem : public ExplicitSystem
    {
    public:
      using CellIterator = Shell::ShellModel::CellIterator;
      /// Pressure [Pa] per unit mid-surface area at a point and time.
      using PressureFunction =
        std::function<double(const dealii::Point<3> &, double)>;
      using Predicate = std::function<bool(const dealii::Point<3> &)>;

      /// @p triangulation must outlive the system.
      ShellExplicitSystem(const dealii::Triangulation<2, 3> &triangulation,
                          const Shell::ShellSection         &section,
                          double                             density,
                          const Shell::ShellModel::DirectorFunction &director,
                          const PressureFunction                    &pressure);

      /// Hold displacement component @p component (0, 1, 2) at zero at the
      /// vertices where @p where holds.
      void
      fix_displacement_component(const Predicate &where,
                                 unsigned int     component);

      void
      initialize_vector(DistributedVector &vector) const override;

      const DistributedVector &
      lumped_mass() const override
      {
        return mass;
      }

      void
      compute_forces(double                   time,
                     double                   time_step,
                     const DistributedVector &displacement,
                     const DistributedVector &velocity,
                     DistributedVector       &internal_force,
                     DistributedVector       &external_force,
                     double                  &plastic_work) override;

      void
      apply_constraints(DistributedVector &acceleration) const override;

      double
      stable_time_step() const override
      {
        return critical_time_step;
      }

      /// The shortest element edge over the in-plane (dilatational) plate
      /// wave speed sqrt(E / (rho (1 - nu^2))), for comparison.
      double
      in_plane_time_step() const;

      /// The displacement of the last compute_forces(), with ghost values.
      const DistributedVector &
      ghosted_displacement() const
      {
        return ghosted_u;
      }

      /// The values of @p vector (with ghosts) on locally owned @p cell's
      /// element.
      Shell::ElementValues
      element_values(const CellIterator      &cell,
                     const DistributedVector &vector) const;

      /**
       * Call @p visit for the locally owned cells that are not eroded with
       * the element, its values in @p vector (with ghosts).
       */
      void
      for_each_intact_cell(
        const DistributedVector                                 &vector,
        const std::function<void(const CellIterator &,
                                 const Shell::ShellElement &,
                                 const Shell::ElementValues &)> &visit) const;

      /**
       * Erode (remove the stiffness and the share of the pressure of) every
       * intact locally owned cell in which the largest principal stress
       * C eps of the displacement of the last compute_forces() reaches
       * @p critical_stress at any integration point (2 x 2 in-plane times
       * the section's points through the thickness). Returns the number of
       * cells eroded now on this rank.
       */
      unsigned int
      erode_overstressed_cells(double critical_stress);

      /// The local plane-stress elasticity of the section.
      const dealii::SymmetricTensor<4, 3> &
      elasticity() const
      {
        return C;
      }

      /// Eroded cells over all ranks. Collective.
      unsigned long long
      n_eroded_cells() const;

      const Shell::ShellModel &
      model() const
      {
        return shell_model;
      }

      const dealii::DoFHandler<2, 3> &
      get_dof_handler() const
      {
        return dof_handler;
      }

      /// The volume of the shell (sum of Shell::element_volume()). Collective.
      double
      material_volume() const;

    private:
      /// What a locally owned cell needs at every step.
      struct CellData
      {
        CellIterator                                 cell;
        std::vector<dealii::types::global_dof_index> dofs;
        dealii::FullMatrix<double>                   stiffness;
        /// The mid-surface Gauss points of the pressure and, per point,
        /// the consistent force of a unit pressure on each dof.
        std::vector<dealii::Point<3>>                    load_points;
        std::vector<Shell::ShellElement::PerDof<double>> load_weights;
        /// The local stress components (row 6 q + i: independent component
        /// i of C eps at integration point q) of each dof; built by the
        /// first erode_overstressed_cells().
        dealii::FullMatrix<double> stress_matrix;
        double                     volume = 0;
        bool                       eroded = false;
      };

      /// The stress matrix of CellData for @p cell at @p quadrature.
      dealii::FullMatrix<double>
      stress_matrix(const CellIterator          &cell,
                    const dealii::Quadrature<3> &quadrature) const;

      /// The data of a locally owned cell.
      const CellData &
      data(const CellIterator &cell) const;

      const dealii::Triangulation<2, 3>  &triangulation;
      const Shell::ShellModel             shell_model;
      const double                        density;
      const PressureFunction              pressure;
      const dealii::SymmetricTensor<4, 3> C;
      const dealii::FESystem<2, 3>        fe;
      dealii::DoFHandler<2, 3>            dof_handler;
      std::vector<CellData>               cells;
      /// Index into cells of each active cell (invalid if not owned).
      std::vector<unsigned int>                    cell_index;
      DistributedVector                            mass;
      DistributedVector                            ghosted_u;
      std::vector<dealii::types::global_dof_index> constrained_dofs;
      double                                       critical_time_step = 0;
    };
  } // namespace Solvers
} // namespace meshfrac

#endif
