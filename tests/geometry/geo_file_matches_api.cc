// meshes/notched_tube.geo builds the same mesh as the gmsh C++ API mesher:
// for a graded notched tube and a tube without notch, `gmsh -3` on the .geo
// file with the same parameters (-setnumber) gives the same number of cells
// and the same volume and boundary areas to round-off (1e-12 relative: both
// place the same vertices by the same formulas; only the order of the
// floating-point sums differs). The .geo file draws the slot's row of cells
// along the whole tube (Geometry/Mesh/Slot sector = whole tube, which the
// API mesh is compared in); the default notch only moves the vertices of
// that row beyond the notch's ends afterwards (doc/theory.md section 2.8).

#include "tests.h"

#include <cstdlib>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <meshfrac/geometry/background_mesh.h>
#include <meshfrac/geometry/boundary_ids.h>
#include <meshfrac/geometry/notched_tube_mesher.h>
#include <sstream>

using namespace dealii;
using namespace meshfrac;

namespace
{
  Geometry::MeshMeasures
  measure(const std::string &msh)
  {
    parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
    Geometry::read_background_mesh(msh, tria);
    return Geometry::measure_mesh(tria);
  }

  void
  compare(meshfrac_test::Log                 &log,
          const std::string                  &label,
          const Geometry::GeometryParameters &g)
  {
    Geometry::write_notched_tube_mesh(g, label + "_api.msh");
    std::ostringstream command;
    command << std::setprecision(17) << "gmsh -3 -v 0 " << MESHFRAC_SOURCE_DIR
            << "/meshes/notched_tube.geo -o " << label << "_geo.msh"
            << " -setnumber outer_diameter " << g.outer_diameter
            << " -setnumber wall_thickness " << g.wall_thickness
            << " -setnumber tube_length " << g.tube_length
            << " -setnumber notch_length " << g.notch_length
            << " -setnumber notch_depth " << g.notch_depth
            << " -setnumber notch_width " << g.notch_width
            << " -setnumber notch_axial_position " << g.notch_axial_position
            << " -setnumber cells_through_thickness "
            << g.cells_through_thickness << " -setnumber cells_across_notch "
            << g.cells_across_notch << " -setnumber cell_size " << g.cell_size
            << " -setnumber far_field_cell_size " << g.far_field_cell_size
            << " -setnumber grading_ratio " << g.grading_ratio
            << " -setnumber refined_zone_length " << g.refined_zone_length
            << " > gmsh.log 2>&1";
    const int status = std::system(command.str().c_str());
    log.check(status == 0, label + " gmsh -3 on the .geo file succeeds");

    const auto api = measure(label + "_api.msh");
    const auto geo = measure(label + "_geo.msh");
    log << label << ": cells api " << api.n_cells << ", geo " << geo.n_cells
        << '\n';
    log.check(api.n_cells == geo.n_cells && geo.n_hexahedra == geo.n_cells,
              label + " same number of hexahedra");
    const auto close = [](const double a, const double b) {
      return std::abs(a - b) <= 1e-12 * std::abs(a);
    };
    // In mm^3 and mm^2: numdiff's absolute tolerance 1e-6 then pins them to
    // 8 digits.
    log << label << ": volume [mm^3] api " << api.material_volume * 1e9
        << ", geo " << geo.material_volume * 1e9 << '\n';
    log.check(close(api.material_volume, geo.material_volume),
              label + " same volume");
    for (const auto &[id, area] : api.boundary_areas)
      {
        const auto   found = geo.boundary_areas.find(id);
        const double other =
          found == geo.boundary_areas.end() ? 0. : found->second;
        log << label << ": " << Geometry::BoundaryIds::name(id)
            << " area [mm^2] api " << area * 1e6 << ", geo " << other * 1e6
            << '\n';
        log.check(close(area, other),
                  label + " same " + Geometry::BoundaryIds::name(id) + " area");
      }
    log.check(api.boundary_areas.size() == geo.boundary_areas.size(),
              label + " same set of boundary ids");
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;

  Geometry::GeometryParameters notched;
  notched.tube_length             = 0.3;
  notched.notch_length            = 0.0508;
  notched.notch_axial_position    = 0.12;
  notched.cell_size               = 2e-3;
  notched.far_field_cell_size     = 8e-3;
  notched.grading_ratio           = 1.2;
  notched.refined_zone_length     = 0.015;
  notched.cells_through_thickness = 3;
  notched.cells_across_notch      = 2;
  notched.slot_sector = Geometry::GeometryParameters::SlotSector::whole_tube;
  compare(log, "notched", notched);

  Geometry::GeometryParameters plain = notched;
  plain.notch_length                 = 0;
  compare(log, "plain", plain);
  return log.status();
}
