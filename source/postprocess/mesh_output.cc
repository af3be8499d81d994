#include <deal.II/base/data_out_base.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>
#include <meshfrac/postprocess/mesh_output.h>

namespace meshfrac
{
  namespace Postprocess
  {
    namespace
    {
      /**
       * The locally owned boundary faces of a triangulation as flat patches
       * with their boundary id as data.
       */
      class BoundaryFaceOutput : public dealii::DataOutInterface<2, 3>
      {
      public:
        explicit BoundaryFaceOutput(
          const dealii::parallel::distributed::Triangulation<3> &triangulation)
        {
          for (const auto &cell : triangulation.active_cell_iterators())
            if (cell->is_locally_owned())
              for (const unsigned int f : cell->face_indices())
                if (cell->face(f)->at_boundary())
                  {
                    dealii::DataOutBase::Patch<2, 3> patch;
                    patch.reference_cell =
                      dealii::ReferenceCells::Quadrilateral;
                    patch.n_subdivisions = 1;
                    patch.patch_index    = patches.size();
                    patch.data.reinit(1, 4);
                    for (unsigned int v = 0; v < 4; ++v)
                      {
                        patch.vertices[v] = cell->face(f)->vertex(v);
                        patch.data(0, v)  = cell->face(f)->boundary_id();
                      }
                    patches.push_back(patch);
                  }
        }

      private:
        const std::vector<dealii::DataOutBase::Patch<2, 3>> &
        get_patches() const override
        {
          return patches;
        }

        std::vector<std::string>
        get_dataset_names() const override
        {
          return {"boundary_id"};
        }

        std::vector<dealii::DataOutBase::Patch<2, 3>> patches;
      };
    } // namespace



    void
    write_background_mesh(
      const dealii::parallel::distributed::Triangulation<3> &triangulation,
      const std::string                                     &directory)
    {
      using namespace dealii;
      const MPI_Comm comm = triangulation.get_communicator();

      Vector<float> material_id(triangulation.n_active_cells());
      Vector<float> subdomain(triangulation.n_active_cells());
      for (const auto &cell : triangulation.active_cell_iterators())
        {
          material_id[cell->active_cell_index()] = cell->material_id();
          subdomain[cell->active_cell_index()]   = cell->subdomain_id();
        }
      DataOut<3> data_out;
      data_out.attach_triangulation(triangulation);
      data_out.add_data_vector(material_id,
                               "material_id",
                               DataOut<3>::type_cell_data);
      data_out.add_data_vector(subdomain,
                               "subdomain",
                               DataOut<3>::type_cell_data);
      data_out.build_patches();
      data_out.write_vtu_in_parallel(directory + "/mesh.vtu", comm);

      BoundaryFaceOutput(triangulation)
        .write_vtu_in_parallel(directory + "/boundary.vtu", comm);
    }
  } // namespace Postprocess
} // namespace meshfrac
