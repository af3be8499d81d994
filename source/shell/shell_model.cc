#include <meshfrac/shell/shell_model.h>
#include <sstream>
#include <stdexcept>

namespace meshfrac
{
  namespace Shell
  {
    using namespace dealii;

    namespace
    {
      /// The vertices of @p cell in deal.II's order.
      std::array<Point<3>, ShellElement::n_nodes>
      cell_vertices(const ShellModel::CellIterator &cell)
      {
        std::array<Point<3>, ShellElement::n_nodes> vertices;
        for (unsigned int v = 0; v < ShellElement::n_nodes; ++v)
          vertices[v] = cell->vertex(v);
        return vertices;
      }
    } // namespace



    ShellModel::ShellModel(const Triangulation<2, 3> &triangulation,
                           const ShellSection        &section,
                           const DirectorFunction    &director)
      : triangulation(triangulation)
      , shell_section(section)
    {
      const std::vector<Point<3>> &vertices = triangulation.get_vertices();
      std::vector<Tensor<1, 3>>    normals(vertices.size());
      if (director)
        for (unsigned int i = 0; i < vertices.size(); ++i)
          normals[i] = director(vertices[i]);
      else
        for (const auto &cell : triangulation.active_cell_iterators())
          {
            const auto positions = cell_vertices(cell);
            for (unsigned int v = 0; v < ShellElement::n_nodes; ++v)
              {
                Tensor<1, 3> n = ShellElement::surface_normal(positions,
                                                              v % 2 ? 1 : -1,
                                                              v / 2 ? 1 : -1);
                n /= n.norm();
                Tensor<1, 3> &sum = normals[cell->vertex_index(v)];
                if (n * sum < 0)
                  {
                    std::ostringstream message;
                    message << "the shell mid-surface mesh is not "
                               "consistently oriented at the vertex ("
                            << cell->vertex(v)
                            << "): give the directors explicitly";
                    throw std::runtime_error(message.str());
                  }
                sum += n;
              }
          }
      frames.resize(vertices.size());
      for (const auto &cell : triangulation.active_cell_iterators())
        for (unsigned int v = 0; v < ShellElement::n_nodes; ++v)
          frames[cell->vertex_index(v)] =
            make_director_frame(normals[cell->vertex_index(v)]);
    }



    ShellElement
    ShellModel::element(const CellIterator &cell) const
    {
      std::array<DirectorFrame, ShellElement::n_nodes> cell_frames;
      for (unsigned int v = 0; v < ShellElement::n_nodes; ++v)
        cell_frames[v] = frames[cell->vertex_index(v)];
      const double h = shell_section.thickness(cell->material_id());
      return ShellElement(cell_vertices(cell), cell_frames, {{h, h, h, h}});
    }
  } // namespace Shell
} // namespace meshfrac
