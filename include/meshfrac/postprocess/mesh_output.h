#ifndef meshfrac_postprocess_mesh_output_h
#define meshfrac_postprocess_mesh_output_h

#include <deal.II/distributed/tria.h>
#include <string>

namespace meshfrac
{
  namespace Postprocess
  {
    /**
     * Write the background mesh for ParaView: @p directory/mesh.vtu with the
     * cells (cell data: material_id, subdomain) and @p directory/boundary.vtu
     * with the boundary faces (cell data: boundary_id). Collective over the
     * triangulation's communicator; each file is one .vtu written with MPI-IO.
     */
    void
    write_background_mesh(
      const dealii::parallel::distributed::Triangulation<3> &triangulation,
      const std::string                                     &directory);
  } // namespace Postprocess
} // namespace meshfrac

#endif
