#ifndef meshfrac_shell_shell_model_h
#define meshfrac_shell_shell_model_h

#include <deal.II/grid/tria.h>
#include <functional>
#include <meshfrac/shell/director_frame.h>
#include <meshfrac/shell/shell_element.h>
#include <meshfrac/shell/shell_section.h>
#include <vector>

namespace meshfrac
{
  namespace Shell
  {
    /**
     * The shell on a mid-surface mesh: one DirectorFrame per vertex and the
     * ShellElement of each cell (its vertices, their frames, the cell's
     * thickness from the ShellSection).
     *
     * The nodal directors are the values of a given function (e.g. the
     * exact normal of a cylinder) or, without one, the normalised averages
     * of the unit normals of the cells around each vertex at that vertex;
     * these must then be consistently oriented (else the constructor
     * throws). Averaged normals are one-sided on the boundary of the mesh
     * (the chord normal of the boundary cell): where the surface continues
     * across a boundary, such as a symmetry plane, give the exact normal,
     * or the symmetry conditions of the two rotations couple.
     */
    class ShellModel
    {
    public:
      /// The director (need not be unit length) at a vertex position.
      using DirectorFunction =
        std::function<dealii::Tensor<1, 3>(const dealii::Point<3> &)>;
      /// The active cells of the mid-surface mesh.
      using CellIterator =
        typename dealii::Triangulation<2, 3>::active_cell_iterator;

      /// @p triangulation must outlive the model.
      ShellModel(const dealii::Triangulation<2, 3> &triangulation,
                 const ShellSection                &section,
                 const DirectorFunction            &director = {});

      /// The frame of vertex @p vertex_index.
      const DirectorFrame &
      frame(const unsigned int vertex_index) const
      {
        return frames[vertex_index];
      }

      /// The element of @p cell.
      ShellElement
      element(const CellIterator &cell) const;

      /// The section of the shell.
      const ShellSection &
      section() const
      {
        return shell_section;
      }

      /// The mid-surface mesh.
      const dealii::Triangulation<2, 3> &
      get_triangulation() const
      {
        return triangulation;
      }

    private:
      const dealii::Triangulation<2, 3> &triangulation;
      const ShellSection                 shell_section;
      std::vector<DirectorFrame>         frames;
    };
  } // namespace Shell
} // namespace meshfrac

#endif
