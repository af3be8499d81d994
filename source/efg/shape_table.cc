#include <algorithm>
#include <array>
#include <boost/iterator/function_output_iterator.hpp>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_nothing.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <meshfrac/efg/box_around.h>
#include <meshfrac/efg/shape_table.h>

namespace meshfrac
{
  namespace EFG
  {
    using namespace dealii;
    namespace bgi = boost::geometry::index;

    template <int dim>
    void
    ShapeTable<dim>::clear_geometry(const unsigned int n_keys)
    {
      key_to_group.assign(n_keys, numbers::invalid_unsigned_int);
      group_point_start = {0};
      points.clear();
      JxW.clear();
      normals.clear();
    }



    template <int dim>
    template <typename FEValuesType>
    void
    ShapeTable<dim>::add_group(const unsigned int  key,
                               const FEValuesType &fe_values)
    {
      key_to_group[key] = group_point_start.size() - 1;
      for (const auto q : fe_values.quadrature_point_indices())
        {
          points.push_back(fe_values.quadrature_point(q));
          JxW.push_back(fe_values.JxW(q));
          if (fe_values.get_update_flags() & update_normal_vectors)
            normals.push_back(fe_values.normal_vector(q));
        }
      group_point_start.push_back(points.size());
    }



    template <int dim>
    void
    ShapeTable<dim>::reinit_cells(
      const parallel::distributed::Triangulation<dim> &tria,
      const unsigned int                               order)
    {
      const MappingQ1<dim> mapping;
      FE_Nothing<dim>      fe;
      FEValues<dim>        fe_values(mapping,
                              fe,
                              QGauss<dim>(order),
                              update_quadrature_points | update_JxW_values);
      clear_geometry(tria.n_active_cells());
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            add_group(cell->active_cell_index(), fe_values);
          }
      finish_geometry();
    }



    template <int dim>
    void
    ShapeTable<dim>::reinit_boundary_faces(
      const parallel::distributed::Triangulation<dim> &tria,
      const unsigned int                               order)
    {
      const MappingQ1<dim> mapping;
      FE_Nothing<dim>      fe;
      FEFaceValues<dim>    fe_values(mapping,
                                  fe,
                                  QGauss<dim - 1>(order),
                                  update_quadrature_points | update_JxW_values |
                                    update_normal_vectors);
      const unsigned int   faces = GeometryInfo<dim>::faces_per_cell;
      clear_geometry(faces * tria.n_active_cells());
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const auto f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              {
                fe_values.reinit(cell, f);
                add_group(faces * cell->active_cell_index() + f, fe_values);
              }
      finish_geometry();
    }



    template <int dim>
    void
    ShapeTable<dim>::reinit_points(const std::vector<Point<dim>> &new_points,
                                   const std::vector<double>     &weights)
    {
      AssertDimension(weights.empty() ? new_points.size() : weights.size(),
                      new_points.size());
      clear_geometry(new_points.size());
      for (unsigned int i = 0; i < new_points.size(); ++i)
        {
          key_to_group[i] = i;
          points.push_back(new_points[i]);
          JxW.push_back(weights.empty() ? 1. : weights[i]);
          group_point_start.push_back(i + 1);
        }
      finish_geometry();
    }



    template <int dim>
    void
    ShapeTable<dim>::finish_geometry()
    {
      std::vector<std::pair<BoundingBox<dim>, unsigned int>> boxes;
      for (unsigned int g = 0; g < n_groups(); ++g)
        if (group_point_start[g + 1] > group_point_start[g])
          {
            boxes.emplace_back(BoundingBox<dim>(std::vector<Point<dim>>(
                                 points.begin() + group_point_start[g],
                                 points.begin() + group_point_start[g + 1])),
                               g);
          }
      group_tree = pack_rtree(boxes);
      entry_start.assign(1, 0);
      group_particle_start.assign(1, 0);
      group_particles.clear();
      entry_local.clear();
      values.clear();
      gradients.clear();
    }



    template <int dim>
    void
    ShapeTable<dim>::compute(const NeighbourSearch<dim> &new_search,
                             const Visibility<dim>      *new_visibility,
                             const double                conditioning_threshold)
    {
      search     = &new_search;
      visibility = new_visibility;
      threshold  = conditioning_threshold;
      rebuild(std::vector<bool>(n_groups(), true));
    }



    template <int dim>
    unsigned int
    ShapeTable<dim>::update(
      const std::vector<BoundingBox<dim>> &changed_regions)
    {
      Assert(search != nullptr, ExcMessage("update() needs compute() first"));
      std::vector<bool> recompute(n_groups(), false);
      const double      reach =
        search->enlargement() * search->get_particles().max_support_radius();
      for (BoundingBox<dim> region : changed_regions)
        {
          region.extend(reach);
          group_tree.query(bgi::intersects(region),
                           boost::make_function_output_iterator(
                             [&](const auto &leaf) {
                               recompute[leaf.second] = true;
                             }));
        }
      rebuild(recompute);
      return std::count(recompute.begin(), recompute.end(), true);
    }



    template <int dim>
    void
    ShapeTable<dim>::rebuild(const std::vector<bool> &recompute)
    {
      const ParticleSet<dim> &particles = search->get_particles();
      const Point<dim>       *positions = particles.get_positions().data();
      const double           *radii     = particles.get_support_radii().data();
      const SymmetricTensor<2, dim> *stretches =
        particles.get_support_stretches().data();
      const double reach =
        search->enlargement() * particles.max_support_radius();

      // The recomputed groups' data, in group order, go to the spare
      // arrays, then are spliced into the live arrays.
      std::vector<unsigned int> &new_entry_counts = spare.point_entry_counts;
      std::vector<unsigned int> &new_group_sizes  = spare.group_particle_counts;
      std::vector<unsigned int> &new_group_particles = spare.group_particles;
      std::vector<unsigned int> &new_entry_local     = spare.entry_local;
      std::vector<double>       &new_values          = spare.values;
      std::vector<Tensor<1, dim>> &new_gradients     = spare.gradients;
      new_entry_counts.clear();
      new_group_sizes.clear();
      new_group_particles.clear();
      new_entry_local.clear();
      new_values.clear();
      new_gradients.clear();
      status.resize(points.size());
      rcond.resize(points.size());

      // Scratch, reused for all points.
      std::vector<unsigned int> candidates, visible, group_entries, group_union;
      std::vector<double>       point_values;
      std::vector<Tensor<1, dim>> point_gradients;

      const auto visible_neighbours = [&](const Point<dim> &x,
                                          const bool        enlarged) {
        search->find(x, enlarged, candidates);
        visible.clear();
        if (visibility == nullptr ||
            !visibility->may_block(box_around(x, reach)))
          visible.swap(candidates);
        else
          for (const unsigned int i : candidates)
            if (!visibility->blocked(x, positions[i]))
              visible.push_back(i);
        point_values.resize(visible.size());
        point_gradients.resize(visible.size());
      };

      for (unsigned int g = 0; g < n_groups(); ++g)
        {
          if (!recompute[g])
            continue;

          const unsigned int group_first_entry = new_values.size();
          group_entries.clear();
          for (unsigned int q = group_point_start[g];
               q < group_point_start[g + 1];
               ++q)
            {
              const Point<dim> &x = points[q];
              visible_neighbours(x, false);
              MLSStatus status_q = MLSStatus::regular;
              bool      ok       = compute_mls(x,
                                    visible.size(),
                                    visible.data(),
                                    positions,
                                    radii,
                                    stretches,
                                    1.,
                                    threshold,
                                    point_values.data(),
                                    point_gradients.data(),
                                    rcond[q]);
              if (!ok)
                {
                  visible_neighbours(x, true);
                  status_q = MLSStatus::enlarged;
                  ok       = compute_mls(x,
                                   visible.size(),
                                   visible.data(),
                                   positions,
                                   radii,
                                   stretches,
                                   search->enlargement(),
                                   threshold,
                                   point_values.data(),
                                   point_gradients.data(),
                                   rcond[q]);
                }
              if (!ok)
                {
                  status_q =
                    visible.empty() ? MLSStatus::removed : MLSStatus::shepard;
                  compute_shepard(x,
                                  visible.size(),
                                  visible.data(),
                                  positions,
                                  radii,
                                  stretches,
                                  search->enlargement(),
                                  point_values.data(),
                                  point_gradients.data());
                }
              status[q] = status_q;
              group_entries.insert(group_entries.end(),
                                   visible.begin(),
                                   visible.end());
              new_values.insert(new_values.end(),
                                point_values.begin(),
                                point_values.end());
              new_gradients.insert(new_gradients.end(),
                                   point_gradients.begin(),
                                   point_gradients.end());
              new_entry_counts.push_back(visible.size());
            }

          group_union = group_entries;
          std::sort(group_union.begin(), group_union.end());
          group_union.erase(std::unique(group_union.begin(), group_union.end()),
                            group_union.end());
          for (unsigned int e = 0; e < group_entries.size(); ++e)
            new_entry_local.push_back(std::lower_bound(group_union.begin(),
                                                       group_union.end(),
                                                       group_entries[e]) -
                                      group_union.begin());
          AssertDimension(new_entry_local.size(),
                          group_first_entry + group_entries.size());
          (void)group_first_entry;
          new_group_particles.insert(new_group_particles.end(),
                                     group_union.begin(),
                                     group_union.end());
          new_group_sizes.push_back(group_union.size());
        }

      splice(recompute);
      count();
    }



    namespace
    {
      /**
       * Replace, in @p data, the segment [old_start[g], old_start[g+1]) of
       * every group g flagged in @p replaced by the next piece of @p pieces
       * (in group order), so that group g then starts at new_start[g];
       * the other groups' segments move in place. Moves to the left go
       * first, in ascending order, then those to the right in descending
       * order: no move overwrites a segment that has still to move (the
       * groups keep their order).
       */
      template <typename T>
      void
      splice_segments(std::vector<T>                  &data,
                      const std::vector<unsigned int> &old_start,
                      const std::vector<unsigned int> &new_start,
                      const std::vector<bool>         &replaced,
                      const std::vector<T>            &pieces)
      {
        const std::size_t n_groups = replaced.size();
        const std::size_t old_size = data.size(), new_size = new_start.back();
        if (new_size > data.capacity())
          data.reserve(new_size + new_size / 16);
        if (new_size > old_size)
          data.resize(new_size);
        for (std::size_t g = 0; g < n_groups; ++g)
          if (!replaced[g] && new_start[g] < old_start[g])
            std::copy(data.begin() + old_start[g],
                      data.begin() + old_start[g + 1],
                      data.begin() + new_start[g]);
        for (std::size_t g = n_groups; g-- > 0;)
          if (!replaced[g] && new_start[g] > old_start[g])
            std::copy_backward(data.begin() + old_start[g],
                               data.begin() + old_start[g + 1],
                               data.begin() + new_start[g + 1]);
        auto piece = pieces.begin();
        for (std::size_t g = 0; g < n_groups; ++g)
          if (replaced[g])
            {
              const std::size_t size = new_start[g + 1] - new_start[g];
              std::copy(piece, piece + size, data.begin() + new_start[g]);
              piece += size;
            }
        if (new_size < old_size)
          data.resize(new_size);
      }
    } // namespace



    template <int dim>
    void
    ShapeTable<dim>::splice(const std::vector<bool> &replaced)
    {
      // The old and new first entry and first group particle of each group
      // (the old ones zero before the first computation).
      const unsigned int n          = n_groups();
      const bool         first_time = entry_start.size() != points.size() + 1;
      std::vector<unsigned int> old_entry(n + 1, 0), new_entry(n + 1, 0),
        old_particle(n + 1, 0), new_particle(n + 1, 0);
      unsigned int piece_point = 0, piece_group = 0;
      for (unsigned int g = 0; g < n; ++g)
        {
          if (!first_time)
            {
              old_entry[g + 1]    = entry_start[group_point_start[g + 1]];
              old_particle[g + 1] = group_particle_start[g + 1];
            }
          unsigned int entries   = old_entry[g + 1] - old_entry[g],
                       particles = old_particle[g + 1] - old_particle[g];
          if (replaced[g])
            {
              entries = 0;
              for (unsigned int q = group_point_start[g];
                   q < group_point_start[g + 1];
                   ++q)
                entries += spare.point_entry_counts[piece_point++];
              particles = spare.group_particle_counts[piece_group++];
            }
          new_entry[g + 1]    = new_entry[g] + entries;
          new_particle[g + 1] = new_particle[g] + particles;
        }

      splice_segments(
        entry_local, old_entry, new_entry, replaced, spare.entry_local);
      splice_segments(values, old_entry, new_entry, replaced, spare.values);
      splice_segments(
        gradients, old_entry, new_entry, replaced, spare.gradients);
      splice_segments(group_particles,
                      old_particle,
                      new_particle,
                      replaced,
                      spare.group_particles);

      // The per-point starts: shifted with their group, or counted anew.
      if (first_time)
        entry_start.assign(points.size() + 1, 0);
      piece_point = 0;
      for (unsigned int g = 0; g < n; ++g)
        {
          unsigned int start = new_entry[g];
          for (unsigned int q = group_point_start[g];
               q < group_point_start[g + 1];
               ++q)
            {
              const unsigned int size =
                replaced[g] ? spare.point_entry_counts[piece_point++] :
                              entry_start[q + 1] - entry_start[q];
              entry_start[q] = start;
              start += size;
            }
        }
      entry_start[points.size()] = new_entry[n];
      group_particle_start       = new_particle;

      // A whole table in the spare arrays (the first computation) is not
      // kept; a crack increment's few groups are, for the next one.
      if (spare.values.size() > values.size() / 8)
        spare = SpareArrays();
    }



    template <int dim>
    void
    ShapeTable<dim>::count()
    {
      report          = ConditioningReport<dim>();
      report.n_points = points.size();
      for (unsigned int q = 0; q < points.size(); ++q)
        {
          switch (status[q])
            {
              case MLSStatus::regular:
                break;
              case MLSStatus::enlarged:
                ++report.n_enlarged;
                break;
              case MLSStatus::shepard:
                ++report.n_shepard;
                break;
              case MLSStatus::removed:
                ++report.n_removed;
                break;
            }
          if (status[q] == MLSStatus::regular ||
              status[q] == MLSStatus::enlarged)
            report.min_rcond = std::min(report.min_rcond, rcond[q]);
          if (status[q] != MLSStatus::regular &&
              report.examples.size() < ConditioningReport<dim>::max_examples)
            report.examples.push_back(points[q]);
        }
    }



    template <int dim>
    double
    ShapeTable<dim>::bytes_per_point() const
    {
      const std::size_t bytes =
        (group_point_start.size() + group_particle_start.size() +
         group_particles.size() + entry_start.size() + entry_local.size()) *
          sizeof(unsigned int) +
        points.size() * (sizeof(Point<dim>) + sizeof(double) + sizeof(double) +
                         sizeof(MLSStatus)) +
        normals.size() * sizeof(Tensor<1, dim>) +
        values.size() * sizeof(double) +
        gradients.size() * sizeof(Tensor<1, dim>);
      return points.empty() ? 0. : static_cast<double>(bytes) / points.size();
    }



    template <int dim>
    void
    ShapeTable<dim>::put_nearest_entries_first(const unsigned int n_nearest)
    {
      const ParticleSet<dim>     &particles = search->get_particles();
      std::vector<unsigned int>   order, rank;
      std::vector<unsigned int>   old_local;
      std::vector<double>         old_values;
      std::vector<Tensor<1, dim>> old_gradients;
      for (unsigned int g = 0; g < n_groups(); ++g)
        {
          const unsigned int *group =
            group_particles.data() + group_particle_start[g];
          for (unsigned int q = group_point_start[g];
               q < group_point_start[g + 1];
               ++q)
            {
              const unsigned int first = entry_start[q];
              const unsigned int n     = entry_start[q + 1] - first;
              if (n <= n_nearest)
                continue;
              // Ties by position: the global indices depend on the
              // partition.
              const auto key = [&](const unsigned int k) {
                const Point<dim> &X =
                  particles.position(group[entry_local[first + k]]);
                std::array<double, dim + 1> key{{X.distance_square(points[q])}};
                for (unsigned int d = 0; d < dim; ++d)
                  key[d + 1] = X[d];
                return key;
              };
              // The distance ranks, then the nearest entries first, each
              // part in its previous order (the search order keeps the
              // accesses to the particles' data local).
              order.resize(n);
              for (unsigned int k = 0; k < n; ++k)
                order[k] = k;
              std::sort(order.begin(),
                        order.end(),
                        [&](const unsigned int a, const unsigned int b) {
                          return key(a) < key(b);
                        });
              rank.resize(n);
              for (unsigned int k = 0; k < n; ++k)
                rank[order[k]] = k;
              for (unsigned int k = 0; k < n; ++k)
                order[k] = k;
              std::stable_partition(order.begin(),
                                    order.end(),
                                    [&](const unsigned int k) {
                                      return rank[k] < n_nearest;
                                    });
              old_local.assign(entry_local.begin() + first,
                               entry_local.begin() + first + n);
              old_values.assign(values.begin() + first,
                                values.begin() + first + n);
              old_gradients.assign(gradients.begin() + first,
                                   gradients.begin() + first + n);
              for (unsigned int k = 0; k < n; ++k)
                {
                  entry_local[first + k] = old_local[order[k]];
                  values[first + k]      = old_values[order[k]];
                  gradients[first + k]   = old_gradients[order[k]];
                }
            }
        }
    }



    template class ShapeTable<3>;
  } // namespace EFG
} // namespace meshfrac
