#ifndef meshfrac_efg_particle_set_h
#define meshfrac_efg_particle_set_h

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/distributed/tria.h>
#include <meshfrac/efg/efg_parameters.h>
#include <vector>

namespace meshfrac
{
  namespace EFG
  {
    /**
     * The EFG particles of one MPI rank: the locally owned particles (local
     * indices 0 .. n_locally_owned()-1) followed by the ghost particles
     * (owned elsewhere, but inside the support region of a locally owned
     * background cell). For every particle: position, volume (the volumes of
     * all owned particles partition the material volume), support and global
     * index. Locally owned particles have contiguous global indices; the
     * degrees of freedom of global particle I are dim*I + c.
     *
     * A support is the ellipsoid |T (x - X)| < r of the particle at X: its
     * radius r is the largest semi-axis, its stretch T a symmetric tensor
     * with eigenvalues r / a_k >= 1 along the semi-axes a_k (the identity
     * for a sphere, EFGParameters::SupportShape; doc/theory.md section 2.3).
     *
     * Ghosts: every rank publishes boxes covering its locally owned cells;
     * a particle whose (fallback-enlarged) support box meets a box of rank
     * s is sent to s (Utilities::MPI::some_to_some). So a support may span
     * any number of cell layers: the support radius is never capped.
     */
    template <int dim>
    class ParticleSet
    {
    public:
      /**
       * Place the particles on the background mesh as EFGParameters say
       * (mesh vertices or cell centres) and exchange the ghosts. Collective.
       */
      void
      build(const dealii::parallel::distributed::Triangulation<dim> &tria,
            const EFGParameters &parameters);

      /**
       * Replace the locally owned particles (e.g. by a perturbed cloud in a
       * test) and exchange the ghosts for the region of the locally owned
       * cells of @p tria. @p ghost_reach is the factor by which the support
       * boxes are enlarged for the ghost exchange. @p support_stretches are
       * the stretches of the supports (empty: spheres). Collective.
       */
      void
      reinit(
        const dealii::parallel::distributed::Triangulation<dim> &tria,
        std::vector<dealii::Point<dim>>                          positions,
        std::vector<double>                                      volumes,
        std::vector<double>                                      support_radii,
        double                                                   ghost_reach,
        std::vector<dealii::SymmetricTensor<2, dim>> support_stretches = {});

      /// Number of locally owned particles.
      unsigned int
      n_locally_owned() const
      {
        return n_owned;
      }

      /// Number of owned plus ghost particles.
      unsigned int
      n_local() const
      {
        return positions.size();
      }

      /// Number of particles on all ranks.
      dealii::types::global_dof_index
      n_global() const
      {
        return n_total;
      }

      /// Position of local particle @p i.
      const dealii::Point<dim> &
      position(const unsigned int i) const
      {
        return positions[i];
      }

      /// All positions (owned, then ghosts).
      const std::vector<dealii::Point<dim>> &
      get_positions() const
      {
        return positions;
      }

      /// Volume of local particle @p i [m^3].
      double
      volume(const unsigned int i) const
      {
        return volumes[i];
      }

      /// Support radius (the largest semi-axis) of local particle @p i [m].
      double
      support_radius(const unsigned int i) const
      {
        return radii[i];
      }

      /// All support radii (owned, then ghosts) [m].
      const std::vector<double> &
      get_support_radii() const
      {
        return radii;
      }

      /// Support stretch T of local particle @p i (the identity for a sphere).
      const dealii::SymmetricTensor<2, dim> &
      support_stretch(const unsigned int i) const
      {
        return stretches[i];
      }

      /**
       * The offset of @p x from local particle @p i in the metric of its
       * support, T_i (x - X_i): @p x lies in the support where its norm is
       * below support_radius(i). The one definition of support coverage,
       * shared by the neighbour search and the bond network.
       */
      dealii::Tensor<1, dim>
      support_offset(const unsigned int i, const dealii::Point<dim> &x) const
      {
        return stretches[i] * (x - positions[i]);
      }

      /// All support stretches (owned, then ghosts).
      const std::vector<dealii::SymmetricTensor<2, dim>> &
      get_support_stretches() const
      {
        return stretches;
      }

      /**
       * The mean number of particles per support that the background cells
       * let expect (support volume / cell volume, averaged over the locally
       * owned cells of all ranks; build() only). A support holding more than
       * a few hundred particles makes the shape tables and the static
       * solver's matrix large (doc/theory.md section 2.3).
       */
      double
      expected_particles_per_support() const
      {
        return expected_per_support;
      }

      /// Global index of local particle @p i.
      dealii::types::global_dof_index
      global_index(const unsigned int i) const
      {
        return global_indices[i];
      }

      /// Global degree of freedom of component @p c of local particle @p i.
      dealii::types::global_dof_index
      dof(const unsigned int i, const unsigned int c) const
      {
        return dim * global_indices[i] + c;
      }

      /// Degrees of freedom of the locally owned particles (dim each).
      dealii::IndexSet
      locally_owned_dofs() const;

      /// Degrees of freedom of the owned and ghost particles.
      dealii::IndexSet
      locally_relevant_dofs() const;

      /// Largest support radius on any rank.
      double
      max_support_radius() const
      {
        return global_max_radius;
      }

      /// Sum of the volumes of the owned particles over all ranks.
      double
      total_volume() const;

      /**
       * For particles on the mesh vertices: per locally owned particle, the
       * integral of its vertex's hat function times the outward normal over
       * the boundary faces with @p boundary_id (a quarter of the area vector
       * of each such face at the vertex; zero away from that boundary).
       * The vectors of all particles sum to the area vector of the
       * boundary. Requires the ghost cells of @p tria, the mesh of build()
       * with Particle placement = mesh vertices.
       */
      std::vector<dealii::Tensor<1, dim>>
      boundary_area_vectors(
        const dealii::parallel::distributed::Triangulation<dim> &tria,
        dealii::types::boundary_id boundary_id) const;

      /// Boxes covering the locally owned cells of the background mesh.
      const std::vector<dealii::BoundingBox<dim>> &
      owned_region() const
      {
        return region;
      }

      /// The communicator of the background mesh (of build() or reinit()).
      MPI_Comm
      get_communicator() const
      {
        return communicator;
      }

    private:
      void
      exchange_ghosts(double ghost_reach);

      MPI_Comm                        communicator         = MPI_COMM_WORLD;
      unsigned int                    n_owned              = 0;
      dealii::types::global_dof_index n_total              = 0;
      dealii::types::global_dof_index first_index          = 0;
      double                          global_max_radius    = 0;
      double                          expected_per_support = 0;
      std::vector<dealii::Point<dim>> positions;
      std::vector<double>             volumes;
      std::vector<double>             radii;
      std::vector<dealii::SymmetricTensor<2, dim>> stretches;
      std::vector<dealii::types::global_dof_index> global_indices;
      std::vector<dealii::BoundingBox<dim>>        region;
      /// Per locally owned particle its mesh vertex (particles on the mesh
      /// vertices only; empty otherwise).
      std::vector<unsigned int> owned_vertices;
    };
  } // namespace EFG
} // namespace meshfrac

#endif
