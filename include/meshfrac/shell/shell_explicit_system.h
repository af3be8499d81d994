#ifndef meshfrac_solvers_shell_explicit_system_h
#define meshfrac_solvers_shell_explicit_system_h

#include <array>
#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <functional>
#include <meshfrac/material/material_parameters.h>
#include <meshfrac/shell/element_matrices.h>
#include <meshfrac/shell/fibre_material.h>
#include <meshfrac/shell/shell_model.h>
#include <meshfrac/shell/solution_series.h>
#include <meshfrac/time_integration/explicit_system.h>
#include <vector>

namespace meshfrac
{
  namespace Shell
  {
    /**
     * The Reissner-Mindlin shell (MITC4 elements, Shell::ShellModel) as an
     * ExplicitSystem for CentralDifference, geometrically nonlinear (total
     * Lagrangian degenerated continuum with finite rotations of the nodal
     * directors) with the bulk material model in plane stress through the
     * thickness:
     *
     *  - dofs of FESystem(FE_Q<2,3>(1)^5) (u_x, u_y, u_z, alpha, beta per
     *    vertex) on a parallel::shared::Triangulation<2,3> (each rank owns
     *    the dofs and cells of its subdomain) or a serial one. The rotation
     *    dofs accumulate rotation increments about the current axes v1, v2
     *    of each node's DirectorFrame: every compute_forces() rotates the
     *    frame of each node by the finite rotation exp([dalpha v1 + dbeta
     *    v2]x) of the increments since the last call (Shell::rotated()), so
     *    rotations of any size compose exactly;
     *  - strains: the Green-Lagrange strain E_ij = (g_i . g_j - G_i . G_j)/2
     *    of the current and reference base vectors of the degenerated
     *    continuum x = sum N_a (x_a + t h_a/2 d_a), with the transverse shear
     *    components E_rt, E_st tied at the MITC4 points (Dvorkin-Bathe:
     *    locking-free, and a rigid motion leaves E = 0), in the local frame
     *    of the reference configuration;
     *  - stress: Shell::FibreMaterial (the Material model of the run in
     *    plane stress, transverse shear elastic) at the 2 x 2 x n points
     *    (n thickness points of the section), with its history per point;
     *    internal force f_k = int S : dE/dq_k dV;
     *  - lumped mass: the row-sum translational mass and the rotary inertia
     *    rho h^3/12 per unit area (Shell::element_lumped_mass()); with a
     *    minimum stable step, selective mass scaling: an element whose own
     *    stable step 2 / omega_e is shorter gets its mass multiplied by
     *    (minimum / (2 / omega_e))^2, which brings it to the minimum
     *    (doc/shell.md "Mass scaling");
     *  - external force: a follower pressure p(X, t) (at the reference
     *    position X of the point) per unit current mid-surface area along
     *    the current normal (oriented with the directors), 2 x 2 points;
     *  - constraints: chosen components of the nodal unknowns (translations
     *    or rotations) held at zero acceleration;
     *  - stable time step: 2 / max_e omega_e, the largest eigenfrequency of
     *    each element's linear elastic stiffness (Young's modulus and
     *    Poisson's ratio of the section) with its share of the lumped mass
     *    (an upper bound of the assembled system's, covering the in-plane,
     *    bending, transverse-shear and rotary modes), computed once with
     *    the scaled masses;
     *  - erosion: erode() removes a cell's stiffness and its share of the
     *    pressure; its mass stays.
     */
    class ShellExplicitSystem : public TimeIntegration::ExplicitSystem
    {
    public:
      /// The active cells of the mid-surface mesh.
      using CellIterator = Shell::ShellModel::CellIterator;
      /// Pressure [Pa] per unit mid-surface area at a point and time.
      using PressureFunction =
        std::function<double(const dealii::Point<3> &, double)>;
      /// A condition on a vertex position.
      using Predicate = std::function<bool(const dealii::Point<3> &)>;
      /// A velocity [m/s] of a vertex position.
      using VelocityFunction =
        std::function<dealii::Tensor<1, 3>(const dealii::Point<3> &)>;

      /**
       * @p triangulation must outlive the system. @p minimum_stable_step > 0
       * scales the mass of every element whose stable step is shorter
       * (selective mass scaling); 0 leaves the masses physical.
       */
      ShellExplicitSystem(const dealii::Triangulation<2, 3>  &triangulation,
                          const Shell::ShellSection          &section,
                          const Material::MaterialParameters &material,
                          const Shell::ShellModel::DirectorFunction &director,
                          const PressureFunction                    &pressure,
                          double minimum_stable_step = 0);

      /**
       * Hold component @p component of the nodal unknowns (u_x, u_y, u_z,
       * alpha, beta: 0 ... 4) at zero acceleration at the vertices where
       * @p where holds. alpha and beta are the rotations about the node's
       * current axes v1 and v2 (Shell::DirectorFrame): on the tube's radial
       * directors v1 is the hoop direction and v2 = e_x, so alpha = 0 keeps
       * the fibre in the cross-section plane (u_x = 0 through the
       * thickness, since beta turns the frame about e_x only).
       */
      void
      fix_component(const Predicate &where, unsigned int component);

      /// The initial velocity of the vertices (translations; the rotations
      /// start at rest). Without it the system starts at rest.
      void
      set_initial_velocity(const VelocityFunction &velocity);

      void
      initialize_vector(
        TimeIntegration::DistributedVector &vector) const override;

      void
      initial_velocity(
        TimeIntegration::DistributedVector &velocity) const override;

      const TimeIntegration::DistributedVector &
      lumped_mass() const override
      {
        return mass;
      }

      void
      compute_forces(double                                    time,
                     double                                    time_step,
                     const TimeIntegration::DistributedVector &displacement,
                     const TimeIntegration::DistributedVector &velocity,
                     TimeIntegration::DistributedVector       &internal_force,
                     TimeIntegration::DistributedVector       &external_force,
                     double &plastic_work) override;

      void
      apply_constraints(
        TimeIntegration::DistributedVector &acceleration) const override;

      double
      stable_time_step() const override
      {
        return critical_time_step;
      }

      /**
       * The independent energy account: stored, the elastic energy of the
       * points of the cells not eroded (FibreMaterial::
       * stored_energy_density() times the point weight); separation, the
       * stored energy of the eroded cells at their erosion. Collective.
       */
      TimeIntegration::StateEnergy
      state_energy() const override;

      /// The shortest element edge over the in-plane (dilatational) plate
      /// wave speed sqrt(E / (rho (1 - nu^2))), for comparison.
      double
      in_plane_time_step() const;

      /// The displacement of the last compute_forces(), with ghost values.
      const TimeIntegration::DistributedVector &
      ghosted_displacement() const
      {
        return ghosted_u;
      }

      /// The current frame (director and rotation axes) of vertex
      /// @p vertex_index of a locally owned cell.
      const Shell::DirectorFrame &
      director_frame(const unsigned int vertex_index) const
      {
        return frames[vertex_index];
      }

      /**
       * The deformation gradient dx/dX of the degenerated continuum at
       * (r, s, t) of locally owned @p cell in the state of the last
       * compute_forces().
       */
      dealii::Tensor<2, 3>
      deformation_gradient(const CellIterator &cell,
                           double              r,
                           double              s,
                           double              t) const;

      /**
       * Erode (remove the stiffness and the share of the pressure of) every
       * intact locally owned cell in which the largest principal Cauchy
       * stress (Shell::FibreMaterial::cauchy_stress()) of the last
       * compute_forces() reaches @p critical_stress at any integration
       * point (2 x 2 in-plane times the section's points through the
       * thickness). Returns the number of cells eroded now on this rank.
       */
      unsigned int
      erode_overstressed_cells(double critical_stress);

      /**
       * The output fields of the locally owned cells: the largest von Mises
       * and max principal Cauchy stress, equivalent plastic strain and
       * temperature over the cell's integration points, damage 1 for an
       * eroded cell and 0 otherwise.
       */
      Shell::CellFields
      cell_fields() const;

      /// Eroded cells over all ranks. Collective.
      unsigned long long
      n_eroded_cells() const;

      /// The shell's mid-surface mesh, directors and section.
      const Shell::ShellModel &
      model() const
      {
        return shell_model;
      }

      /// The degrees of freedom of the nodal unknowns (u_x, u_y, u_z, alpha,
      /// beta).
      const dealii::DoFHandler<2, 3> &
      get_dof_handler() const
      {
        return dof_handler;
      }

      /// The volume of the shell (sum of Shell::element_volume()). Collective.
      double
      material_volume() const;

      /// The translational mass that mass scaling added, over the physical
      /// mass (density times material_volume()); 0 without scaling.
      double
      added_mass_fraction() const
      {
        return mass_added_fraction;
      }

      /// The number of elements whose mass was scaled, over all ranks.
      unsigned long long
      n_mass_scaled_cells() const
      {
        return n_scaled_cells;
      }

    private:
      /// An integration point of a cell, in the reference configuration.
      struct PointData
      {
        /// Natural coordinates.
        double r, s, t;
        /// Volume weight |det J| w.
        double weight;
        /// ShellElement::covariant_to_local() of the reference.
        dealii::Tensor<2, 3> to_local;
        /// The reference metric G_i . G_j.
        dealii::SymmetricTensor<2, 3> metric;
        Shell::FibrePointState        state;
      };

      /// The reference values of the MITC4 tying points at one thickness
      /// coordinate t: G_r . G_t at (0, -1), (0, 1); G_s . G_t at (-1, 0),
      /// (1, 0).
      struct TyingData
      {
        double                t;
        std::array<double, 4> metric;
      };

      /// What a locally owned cell needs at every step.
      struct CellData
      {
        CellIterator                                 cell;
        std::vector<dealii::types::global_dof_index> dofs;
        double                                       thickness = 0;
        /// The points, 4 in-plane points per thickness level, level by
        /// level; one TyingData per level.
        std::vector<PointData> points;
        std::vector<TyingData> tying;
        /// The reference positions of the 2 x 2 mid-surface points of the
        /// pressure and the orientation (+1 or -1) of g_r x g_s there
        /// relative to the directors.
        std::vector<dealii::Point<3>> load_points;
        double                        orientation = 1;
        double                        volume      = 0;
        bool                          eroded      = false;
      };

      /// The elastic energy of the points of @p data [J].
      double
      stored_energy(const CellData &data) const;

      /// The data of a locally owned cell.
      const CellData &
      data(const CellIterator &cell) const;

      /// The element of @p data's cell in the current configuration (last
      /// displacement and frames).
      Shell::ShellElement
      current_element(const CellData &data) const;

      /// Rotate the frames by the rotation increments of ghosted_u.
      void
      update_frames();

      /// Add the internal force of @p data's cell to @p forces, updating
      /// the states of its points; returns the plastic work of the step.
      double
      add_internal_force(CellData                            &data,
                         const Shell::ShellElement           &current,
                         double                               time_step,
                         Shell::ShellElement::PerDof<double> &forces) const;

      const dealii::Triangulation<2, 3> &triangulation;
      const Shell::ShellModel            shell_model;
      const Shell::FibreMaterial         material;
      /// The stored energy of the cells eroded on this rank, at their
      /// erosion [J].
      double eroded_energy = 0;
      const PressureFunction             pressure;
      const dealii::FESystem<2, 3>       fe;
      dealii::DoFHandler<2, 3>           dof_handler;
      std::vector<CellData>              cells;
      /// Index into cells of each active cell (invalid if not owned).
      std::vector<unsigned int> cell_index;
      /// The current frame of each vertex (those of locally owned cells).
      std::vector<Shell::DirectorFrame> frames;
      /// The vertices of locally owned cells with their alpha and beta
      /// dofs and the values of these at the last frame update.
      struct Node
      {
        unsigned int                                   vertex;
        std::array<dealii::types::global_dof_index, 2> dofs;
        std::array<double, 2>                          rotation;
      };
      std::vector<Node>                            nodes;
      TimeIntegration::DistributedVector           mass;
      TimeIntegration::DistributedVector           ghosted_u;
      std::vector<dealii::types::global_dof_index> constrained_dofs;
      VelocityFunction                             velocity_function;
      double                                       critical_time_step = 0;
      double                                       mass_added_fraction = 0;
      unsigned long long                           n_scaled_cells      = 0;
      /// Plastic work of the locally owned cells so far [J].
      double plastic_work = 0;
    };
  } // namespace Shell
} // namespace meshfrac

#endif
