#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <cmath>
#include <deal.II/grid/grid_in.h>
#include <meshfrac/geometry/background_mesh.h>
#include <meshfrac/geometry/boundary_ids.h>
#include <stdexcept>

namespace meshfrac
{
  namespace Geometry
  {
    void
    read_background_mesh(
      const std::string                               &msh_file,
      dealii::parallel::distributed::Triangulation<3> &triangulation)
    {
      dealii::GridIn<3> grid_in;
      grid_in.attach_triangulation(triangulation);
      grid_in.read_msh(msh_file);
      for (const auto &cell : triangulation.active_cell_iterators())
        if (!cell->reference_cell().is_hyper_cube())
          throw std::runtime_error("the mesh '" + msh_file +
                                   "' has a cell that is not a hexahedron");
    }



    void
    refine_near_notch(
      const GeometryParameters                        &geometry,
      dealii::parallel::distributed::Triangulation<3> &triangulation)
    {
      if (!geometry.has_notch())
        return;
      const double margin = geometry.notch_refinement_margin;
      for (unsigned int level = 0; level < geometry.notch_refinement_levels;
           ++level)
        {
          for (const auto &cell : triangulation.active_cell_iterators())
            if (cell->is_locally_owned())
              {
                const dealii::Point<3> c = cell->center();
                const double           r = std::hypot(c[1], c[2]);
                // Arc length from the notch's mid-plane z = 0 (at angle 0).
                const double arc = r * std::abs(std::atan2(c[2], c[1]));
                if (c[0] > geometry.notch_start() - margin &&
                    c[0] < geometry.notch_end() + margin &&
                    arc < 0.5 * geometry.notch_width + margin)
                  cell->set_refine_flag();
              }
          triangulation.execute_coarsening_and_refinement();
        }
    }



    MeshMeasures
    measure_mesh(
      const dealii::parallel::distributed::Triangulation<3> &triangulation)
    {
      using namespace dealii;
      const MPI_Comm comm = triangulation.get_communicator();

      // A trilinear map has a Jacobian determinant of degree <= 2 in each
      // coordinate: 2-point Gauss integrates it exactly.
      const MappingQ<3> mapping(1);
      const FE_Q<3>     fe(1);
      const QGauss<3>   quadrature(2);
      const QGauss<2>   face_quadrature(2);
      FEValues<3>       fe_values(mapping, fe, quadrature, update_JxW_values);
      FEFaceValues<3>   fe_face_values(mapping,
                                     fe,
                                     face_quadrature,
                                     update_JxW_values);

      MeshMeasures        measures;
      double              n_cells = 0, n_hex = 0;
      double              min_diameter = 1e300, max_diameter = 0;
      std::vector<double> areas(BoundaryIds::all.size() + 1, 0.);
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            n_cells += 1;
            n_hex += cell->reference_cell().is_hyper_cube() ? 1 : 0;
            min_diameter = std::min(min_diameter, cell->diameter());
            max_diameter = std::max(max_diameter, cell->diameter());
            fe_values.reinit(typename Triangulation<3>::cell_iterator(cell));
            for (const unsigned int q : fe_values.quadrature_point_indices())
              measures.material_volume += fe_values.JxW(q);
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                {
                  fe_face_values.reinit(
                    typename Triangulation<3>::cell_iterator(cell), f);
                  const auto id   = cell->face(f)->boundary_id();
                  const auto slot = std::find(BoundaryIds::all.begin(),
                                              BoundaryIds::all.end(),
                                              id) -
                                    BoundaryIds::all.begin();
                  for (const unsigned int q :
                       fe_face_values.quadrature_point_indices())
                    areas[slot] += fe_face_values.JxW(q);
                }
          }
      measures.material_volume =
        Utilities::MPI::sum(measures.material_volume, comm);
      measures.n_cells = static_cast<types::global_cell_index>(
        Utilities::MPI::sum(n_cells, comm) + 0.5);
      measures.n_hexahedra = static_cast<types::global_cell_index>(
        Utilities::MPI::sum(n_hex, comm) + 0.5);
      measures.min_cell_diameter = Utilities::MPI::min(min_diameter, comm);
      measures.max_cell_diameter = Utilities::MPI::max(max_diameter, comm);
      Utilities::MPI::sum(areas, comm, areas);
      for (unsigned int i = 0; i < BoundaryIds::all.size(); ++i)
        measures.boundary_areas[BoundaryIds::all[i]] = areas[i];
      // Faces with an id that is not one of ours (e.g. 0: not in a physical
      // group).
      if (areas.back() > 0)
        measures.boundary_areas[numbers::invalid_boundary_id] = areas.back();
      return measures;
    }
  } // namespace Geometry
} // namespace meshfrac
