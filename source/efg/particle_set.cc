#include <algorithm>
#include <array>
#include <cmath>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/numerics/rtree.h>
#include <iostream>
#include <map>
#include <meshfrac/efg/box_around.h>
#include <meshfrac/efg/particle_set.h>

namespace meshfrac
{
  namespace EFG
  {
    using namespace dealii;

    namespace
    {
      /// Longest edge of a cell: the local particle spacing of its particles.
      template <typename CellIterator>
      double
      longest_edge(const CellIterator &cell)
      {
        double longest = 0;
        for (const auto l : cell->line_indices())
          longest = std::max(longest, cell->line(l)->diameter());
        return longest;
      }

      /**
       * The spacing tensor H = sum_k e_k (x) e_k of a hexahedron, e_k the mean
       * of its four edges in direction k: for a box with edges h_k along the
       * unit vectors q_k it is sum_k h_k^2 q_k (x) q_k, so q^T H q is the
       * squared spacing in direction q.
       */
      template <int dim, typename CellIterator>
      SymmetricTensor<2, dim>
      spacing_tensor(const CellIterator &cell)
      {
        SymmetricTensor<2, dim> H;
        for (unsigned int k = 0; k < dim; ++k)
          {
            // The lexicographic vertex v and v + 2^k span an edge along k.
            Tensor<1, dim> e;
            for (const unsigned int v : cell->vertex_indices())
              if ((v & (1U << k)) == 0)
                e += cell->vertex(v | (1U << k)) - cell->vertex(v);
            e /= GeometryInfo<dim>::vertices_per_cell / 2;
            H += symmetrize(outer_product(e, e));
          }
        return H;
      }

      /**
       * The ellipsoidal support of a particle whose cells have the spacing
       * tensors @p H_cells: its axes q_k are the eigenvectors of their mean,
       * its semi-axes a_k = @p factor x max over the cells of
       * sqrt(q_k^T H q_k). Returns the radius r = max a_k and the stretch
       * T = sum_k (r / a_k) q_k (x) q_k.
       */
      template <int dim>
      std::pair<double, SymmetricTensor<2, dim>>
      ellipsoidal_support(const std::vector<SymmetricTensor<2, dim>> &H_cells,
                          const double                                factor)
      {
        SymmetricTensor<2, dim> mean;
        for (const auto &H : H_cells)
          mean += H;
        const auto              axes = eigenvectors(mean);
        std::array<double, dim> semi_axes;
        for (unsigned int k = 0; k < dim; ++k)
          {
            double square = 0;
            for (const auto &H : H_cells)
              square = std::max(square, axes[k].second * (H * axes[k].second));
            semi_axes[k] = factor * std::sqrt(square);
          }
        const double r = *std::max_element(semi_axes.begin(), semi_axes.end());
        SymmetricTensor<2, dim> T;
        for (unsigned int k = 0; k < dim; ++k)
          T += (r / semi_axes[k]) *
               symmetrize(outer_product(axes[k].second, axes[k].second));
        return {r, T};
      }

      /**
       * Above this many particles expected per spherical support build()
       * warns (doc/theory.md section 2.3: about 34 for cubic cells at
       * factor 2, 300 for cells of aspect ratio 3).
       */
      constexpr double max_expected_per_sphere = 200;

      /// Number of consecutive owned cells that share one region box.
      constexpr unsigned int cells_per_region_box = 16;
    } // namespace



    template <int dim>
    void
    ParticleSet<dim>::build(
      const parallel::distributed::Triangulation<dim> &tria,
      const EFGParameters                             &parameters)
    {
      std::vector<Point<dim>>              owned_positions;
      std::vector<unsigned int>            vertices_of_owned;
      std::vector<double>                  owned_volumes, owned_radii;
      std::vector<SymmetricTensor<2, dim>> owned_stretches;
      const types::subdomain_id my_rank = tria.locally_owned_subdomain();
      const bool                ellipsoids =
        parameters.support_shape == EFGParameters::SupportShape::ellipsoid;
      const double factor = parameters.support_factor;

      // The support of a particle: the ball of radius factor x @p longest
      // (its cells' longest edge) or the ellipsoid of the spacing tensors
      // @p H_cells of its cells.
      const auto add_support =
        [&](const double                                longest,
            const std::vector<SymmetricTensor<2, dim>> &H_cells) {
          if (ellipsoids)
            {
              const auto [r, T] = ellipsoidal_support(H_cells, factor);
              owned_radii.push_back(r);
              owned_stretches.push_back(T);
            }
          else
            {
              owned_radii.push_back(factor * longest);
              owned_stretches.push_back(unit_symmetric_tensor<dim>());
            }
        };

      // Support volume / cell volume, summed over the owned cells.
      double expected_sum = 0;
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          expected_sum +=
            (ellipsoids ? std::sqrt(determinant(spacing_tensor<dim>(cell))) :
                          std::pow(longest_edge(cell), dim)) *
            std::pow(factor, dim) * 4. / 3. * numbers::PI / cell->measure();

      if (parameters.particle_placement ==
          EFGParameters::ParticlePlacement::cell_centres)
        for (const auto &cell : tria.active_cell_iterators())
          {
            if (!cell->is_locally_owned())
              continue;
            owned_positions.push_back(cell->center());
            owned_volumes.push_back(cell->measure());
            add_support(longest_edge(cell),
                        ellipsoids ?
                          std::vector<SymmetricTensor<2, dim>>{
                            spacing_tensor<dim>(cell)} :
                          std::vector<SymmetricTensor<2, dim>>{});
          }
      else
        {
          // Mesh vertices. A vertex belongs to the rank with the smallest
          // subdomain id among its cells (all of them are owned or ghost cells
          // if one of them is owned), and its volume is the integral of its
          // trilinear hat function over those cells: the hat functions sum to
          // one, so the volumes partition the material volume.
          const unsigned int               n_vertices = tria.n_vertices();
          std::vector<types::subdomain_id> owner(n_vertices,
                                                 numbers::invalid_subdomain_id);
          std::vector<double> spacing(n_vertices, 0), volume(n_vertices, 0);
          std::vector<std::vector<SymmetricTensor<2, dim>>> H_of_vertex(
            ellipsoids ? n_vertices : 0);
          const MappingQ1<dim> mapping;
          FE_Q<dim>            fe(1);
          FEValues<dim>        fe_values(mapping,
                                  fe,
                                  QGauss<dim>(2),
                                  update_values | update_JxW_values);
          for (const auto &cell : tria.active_cell_iterators())
            if (!cell->is_artificial())
              {
                const SymmetricTensor<2, dim> H = ellipsoids ?
                                                    spacing_tensor<dim>(cell) :
                                                    SymmetricTensor<2, dim>();
                for (const auto v : cell->vertex_indices())
                  {
                    const unsigned int i = cell->vertex_index(v);
                    owner[i]   = std::min(owner[i], cell->subdomain_id());
                    spacing[i] = std::max(spacing[i], longest_edge(cell));
                    if (ellipsoids)
                      H_of_vertex[i].push_back(H);
                  }
              }
          for (const auto &cell : tria.active_cell_iterators())
            if (!cell->is_artificial())
              {
                fe_values.reinit(cell);
                for (const auto v : cell->vertex_indices())
                  if (owner[cell->vertex_index(v)] == my_rank)
                    for (const auto q : fe_values.quadrature_point_indices())
                      volume[cell->vertex_index(v)] +=
                        fe_values.shape_value(v, q) * fe_values.JxW(q);
              }
          const auto &vertices = tria.get_vertices();
          for (unsigned int i = 0; i < n_vertices; ++i)
            if (owner[i] == my_rank)
              {
                owned_positions.push_back(vertices[i]);
                owned_volumes.push_back(volume[i]);
                add_support(spacing[i],
                            ellipsoids ?
                              H_of_vertex[i] :
                              std::vector<SymmetricTensor<2, dim>>{});
                vertices_of_owned.push_back(i);
              }
        }

      reinit(tria,
             std::move(owned_positions),
             std::move(owned_volumes),
             std::move(owned_radii),
             parameters.fallback_support_factor,
             std::move(owned_stretches));
      owned_vertices       = std::move(vertices_of_owned);
      expected_per_support = Utilities::MPI::sum(expected_sum, communicator) /
                             tria.n_global_active_cells();
      if (!ellipsoids && expected_per_support > max_expected_per_sphere &&
          Utilities::MPI::this_mpi_process(communicator) == 0)
        std::cerr << "meshfrac: warning: EFG/Support shape = sphere: a "
                  << "support is expected to hold "
                  << static_cast<unsigned int>(expected_per_support)
                  << " particles (more than " << max_expected_per_sphere
                  << ": the longest cell edges set the radius; slow and "
                  << "memory-hungry); set EFG/Support shape = ellipsoid, or "
                  << "make the cells about cubic (Geometry/Mesh/Cells through "
                  << "thickness, Cell size)" << std::endl;
    }



    template <int dim>
    std::vector<Tensor<1, dim>>
    ParticleSet<dim>::boundary_area_vectors(
      const parallel::distributed::Triangulation<dim> &tria,
      const types::boundary_id                         boundary_id) const
    {
      Assert(owned_vertices.size() == n_owned,
             ExcMessage("The particles are not the mesh vertices."));
      std::vector<unsigned int> owned_index(tria.n_vertices(),
                                            numbers::invalid_unsigned_int);
      for (unsigned int i = 0; i < n_owned; ++i)
        owned_index[owned_vertices[i]] = i;
      // The integral of a vertex's bilinear hat function times the outward
      // normal over a face is a quarter of the face's area vector
      // (the cross product of the diagonals / 2) when the face is a
      // parallelogram, and close to it otherwise.
      std::vector<Tensor<1, dim>> areas(n_owned);
      for (const auto &cell : tria.active_cell_iterators())
        if (!cell->is_artificial())
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                cell->face(f)->boundary_id() == boundary_id)
              {
                const auto     face = cell->face(f);
                Tensor<1, dim> area =
                  0.5 * cross_product_3d(face->vertex(3) - face->vertex(0),
                                         face->vertex(2) - face->vertex(1));
                if (area * (face->center() - cell->center()) < 0)
                  area = -area;
                for (const unsigned int v : face->vertex_indices())
                  if (owned_index[face->vertex_index(v)] !=
                      numbers::invalid_unsigned_int)
                    areas[owned_index[face->vertex_index(v)]] += 0.25 * area;
              }
      return areas;
    }



    template <int dim>
    void
    ParticleSet<dim>::reinit(
      const parallel::distributed::Triangulation<dim> &tria,
      std::vector<Point<dim>>                          new_positions,
      std::vector<double>                              new_volumes,
      std::vector<double>                              new_radii,
      const double                                     ghost_reach,
      std::vector<SymmetricTensor<2, dim>>             new_stretches)
    {
      communicator = tria.get_communicator();
      owned_vertices.clear();
      positions = std::move(new_positions);
      volumes   = std::move(new_volumes);
      radii     = std::move(new_radii);
      stretches = std::move(new_stretches);
      n_owned   = positions.size();
      if (stretches.empty())
        stretches.assign(n_owned, unit_symmetric_tensor<dim>());
      AssertDimension(volumes.size(), n_owned);
      AssertDimension(radii.size(), n_owned);
      AssertDimension(stretches.size(), n_owned);

      const types::global_dof_index n = n_owned;
      first_index                     = 0;
      MPI_Exscan(&n, &first_index, 1, MPI_UINT64_T, MPI_SUM, communicator);
      if (Utilities::MPI::this_mpi_process(communicator) == 0)
        first_index = 0;
      n_total = Utilities::MPI::sum(n, communicator);
      global_indices.resize(n_owned);
      for (unsigned int i = 0; i < n_owned; ++i)
        global_indices[i] = first_index + i;

      // Boxes over chunks of consecutive owned cells (the p4est order keeps
      // them compact).
      region.clear();
      unsigned int n_in_box = 0;
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const BoundingBox<dim> box = cell->bounding_box();
            if (n_in_box == 0)
              region.push_back(box);
            else
              region.back().merge_with(box);
            n_in_box = (n_in_box + 1) % cells_per_region_box;
          }

      exchange_ghosts(ghost_reach);
    }



    template <int dim>
    void
    ParticleSet<dim>::exchange_ghosts(const double ghost_reach)
    {
      const unsigned int my_rank =
        Utilities::MPI::this_mpi_process(communicator);
      constexpr unsigned int n_stretch_components =
        SymmetricTensor<2, dim>::n_independent_components;
      std::vector<double> my_boxes;
      for (const auto &box : region)
        for (unsigned int d = 0; d < dim; ++d)
          {
            my_boxes.push_back(box.get_boundary_points().first[d]);
            my_boxes.push_back(box.get_boundary_points().second[d]);
          }
      const auto all_boxes = Utilities::MPI::all_gather(communicator, my_boxes);

      std::vector<std::pair<BoundingBox<dim>, unsigned int>> remote_boxes;
      for (unsigned int rank = 0; rank < all_boxes.size(); ++rank)
        if (rank != my_rank)
          for (unsigned int b = 0; b < all_boxes[rank].size(); b += 2 * dim)
            {
              Point<dim> lower, upper;
              for (unsigned int d = 0; d < dim; ++d)
                {
                  lower[d] = all_boxes[rank][b + 2 * d];
                  upper[d] = all_boxes[rank][b + 2 * d + 1];
                }
              remote_boxes.emplace_back(BoundingBox<dim>({lower, upper}), rank);
            }
      const auto tree = pack_rtree(remote_boxes);

      namespace bgi = boost::geometry::index;
      std::map<unsigned int, std::vector<double>>            to_send;
      std::vector<std::pair<BoundingBox<dim>, unsigned int>> hits;
      for (unsigned int i = 0; i < n_owned; ++i)
        {
          const BoundingBox<dim> support =
            box_around(positions[i], ghost_reach * radii[i], stretches[i]);
          hits.clear();
          tree.query(bgi::intersects(support), std::back_inserter(hits));
          std::vector<unsigned int> ranks;
          for (const auto &hit : hits)
            ranks.push_back(hit.second);
          std::sort(ranks.begin(), ranks.end());
          ranks.erase(std::unique(ranks.begin(), ranks.end()), ranks.end());
          for (const unsigned int rank : ranks)
            {
              auto &buffer = to_send[rank];
              buffer.push_back(static_cast<double>(global_indices[i]));
              for (unsigned int d = 0; d < dim; ++d)
                buffer.push_back(positions[i][d]);
              buffer.push_back(volumes[i]);
              buffer.push_back(radii[i]);
              for (unsigned int k = 0; k < n_stretch_components; ++k)
                buffer.push_back(stretches[i].access_raw_entry(k));
            }
        }

      positions.resize(n_owned);
      volumes.resize(n_owned);
      radii.resize(n_owned);
      stretches.resize(n_owned);
      global_indices.resize(n_owned);
      const auto received = Utilities::MPI::some_to_some(communicator, to_send);
      for (const auto &[rank, buffer] : received)
        for (unsigned int b = 0; b < buffer.size();
             b += dim + 3 + n_stretch_components)
          {
            global_indices.push_back(
              static_cast<types::global_dof_index>(buffer[b]));
            Point<dim> x;
            for (unsigned int d = 0; d < dim; ++d)
              x[d] = buffer[b + 1 + d];
            positions.push_back(x);
            volumes.push_back(buffer[b + 1 + dim]);
            radii.push_back(buffer[b + 2 + dim]);
            SymmetricTensor<2, dim> T;
            for (unsigned int k = 0; k < n_stretch_components; ++k)
              T.access_raw_entry(k) = buffer[b + 3 + dim + k];
            stretches.push_back(T);
          }

      global_max_radius =
        Utilities::MPI::max(radii.empty() ?
                              0. :
                              *std::max_element(radii.begin(), radii.end()),
                            communicator);
    }



    template <int dim>
    IndexSet
    ParticleSet<dim>::locally_owned_dofs() const
    {
      IndexSet owned(dim * n_total);
      owned.add_range(dim * first_index, dim * (first_index + n_owned));
      owned.compress();
      return owned;
    }



    template <int dim>
    IndexSet
    ParticleSet<dim>::locally_relevant_dofs() const
    {
      IndexSet                             relevant = locally_owned_dofs();
      std::vector<types::global_dof_index> ghosts;
      for (unsigned int i = n_owned; i < n_local(); ++i)
        for (unsigned int c = 0; c < dim; ++c)
          ghosts.push_back(dof(i, c));
      std::sort(ghosts.begin(), ghosts.end());
      relevant.add_indices(ghosts.begin(), ghosts.end());
      relevant.compress();
      return relevant;
    }



    template <int dim>
    double
    ParticleSet<dim>::total_volume() const
    {
      double sum = 0;
      for (unsigned int i = 0; i < n_owned; ++i)
        sum += volumes[i];
      return Utilities::MPI::sum(sum, communicator);
    }



    template class ParticleSet<3>;
  } // namespace EFG
} // namespace meshfrac
