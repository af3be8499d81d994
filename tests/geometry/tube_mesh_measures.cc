// The gmsh-built notched tube, read into a parallel::distributed
// triangulation: all cells are hexahedra, and the material volume and the
// area of every boundary agree with the closed form of the exact geometry
// (annulus minus slot) to within the error of the discretisation of the
// curved surfaces, for two different geometries.
//
// Tolerances. The vertices lie on the exact circles and the faces are
// bilinear, so every circle is replaced by an inscribed polygon whose chords
// span at most dtheta (measured on the mesh). A chord of angle dtheta
// shortens its arc by the relative amount 1 - sin(dtheta/2)/(dtheta/2)
// ~ dtheta^2/24, and a triangle under it loses 1 - sin(dtheta)/dtheta
// ~ dtheta^2/6 of the sector's area. Hence, relative to the exact values,
//   inner/outer surface areas:  -dtheta^2/24 <= error <= 0,
//   end faces, volume:          -dtheta^2/6  <= error <= 0,
// (times 1.02 for the higher-order terms of the expansions). The notch's
// faces are planes (the flanks z = +-w/2, the slot ends) and one narrow
// strip of the bottom circle, chord width w: relative error below
// (w/r_bottom)^2/24 ~ 1e-5; we allow 1e-4. With the notch present the
// slot volume (0.5 ... 3% of the volume error bound) is subtracted: it is
// checked by the notch area, whose faces exist only if the slot was cut.

#include "tests.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <meshfrac/core/mpi_tools.h>
#include <meshfrac/geometry/background_mesh.h>
#include <meshfrac/geometry/boundary_ids.h>
#include <meshfrac/geometry/notched_tube_mesher.h>
#include <meshfrac/geometry/tube_closed_form.h>

using namespace dealii;
using namespace meshfrac;

namespace
{
  /// Largest angle spanned by a boundary face on the inner or outer surface.
  double
  largest_chord_angle(const parallel::distributed::Triangulation<3> &tria)
  {
    double largest = 0;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto f : cell->face_indices())
          if (cell->face(f)->at_boundary() &&
              (cell->face(f)->boundary_id() ==
                 Geometry::BoundaryIds::inner_surface ||
               cell->face(f)->boundary_id() ==
                 Geometry::BoundaryIds::outer_surface))
            for (unsigned int a = 0; a < 4; ++a)
              for (unsigned int b = 0; b < 4; ++b)
                {
                  const Point<3> p = cell->face(f)->vertex(a),
                                 q = cell->face(f)->vertex(b);
                  const double cosine =
                    (p[1] * q[1] + p[2] * q[2]) /
                    (std::hypot(p[1], p[2]) * std::hypot(q[1], q[2]));
                  largest = std::max(largest, std::acos(std::min(1.0, cosine)));
                }
    return Utilities::MPI::max(largest, tria.get_communicator());
  }

  void
  check_geometry(meshfrac_test::Log                 &log,
                 const std::string                  &label,
                 const Geometry::GeometryParameters &geometry)
  {
    const std::string msh = label + ".msh";
    run_on_root(MPI_COMM_WORLD,
                [&]() { Geometry::write_notched_tube_mesh(geometry, msh); });
    parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
    Geometry::read_background_mesh(msh, tria);
    const auto measures = Geometry::measure_mesh(tria);

    const double dtheta = largest_chord_angle(tria);
    log << "geometry " << label << ": " << measures.n_cells
        << " cells, largest chord angle " << dtheta << " rad\n";
    log.check(measures.n_cells > 0 && measures.n_hexahedra == measures.n_cells,
              "all cells are hexahedra");

    // Printed in mm^3 or mm^2 and the relative errors in ppm (1e-6), so
    // that numdiff's absolute tolerance 1e-6 pins them to 8 digits.
    const auto report = [&](const std::string &what,
                            const double       computed,
                            const double       exact,
                            const double       lower,
                            const double       upper) {
      const double error  = (computed - exact) / exact;
      const bool   volume = (what == "material volume");
      const double mm     = volume ? 1e9 : 1e6;
      log << "  " << what << (volume ? " [mm^3]" : " [mm^2]") << ": mesh "
          << computed * mm << ", exact " << exact * mm
          << ", relative error [ppm] " << error * 1e6 << " (allowed ["
          << lower * 1e6 << ", " << upper * 1e6 << "])\n";
      log.check(error >= lower && error <= upper, label + " " + what);
    };
    const double volume_bound    = 1.02 * dtheta * dtheta / 6;
    const double perimeter_bound = 1.02 * dtheta * dtheta / 24;
    report("material volume",
           measures.material_volume,
           Geometry::exact_material_volume(geometry),
           -volume_bound,
           0);

    const auto exact_areas = Geometry::exact_boundary_areas(geometry);
    for (const auto id : Geometry::BoundaryIds::all)
      {
        if (exact_areas.at(id) == 0)
          continue;
        const bool curved = id == Geometry::BoundaryIds::inner_surface ||
                            id == Geometry::BoundaryIds::outer_surface;
        const bool end = id == Geometry::BoundaryIds::ignition_end ||
                         id == Geometry::BoundaryIds::far_end;
        const double lower = curved ? -perimeter_bound :
                             end    ? -volume_bound :
                                      -1e-4;
        const double upper = curved || end ? 0 : 1e-4;
        const auto   found = measures.boundary_areas.find(id);
        report(Geometry::BoundaryIds::name(id) + " area",
               found == measures.boundary_areas.end() ? 0. : found->second,
               exact_areas.at(id),
               lower,
               upper);
      }
    log.check(measures.boundary_areas.count(numbers::invalid_boundary_id) == 0,
              label + " every boundary face has one of the named boundary ids");
  }

  /**
   * Geometry @p geometry refined near its notch (Mesh/Notch refinement
   * levels = 1): the refined cells are split at the midpoints of their
   * straight edges and bilinear faces, so the volume and the boundary areas
   * are those of the unrefined mesh to round-off (1e-12); each refined cell
   * becomes 8, and the smallest cell diameter halves (the smallest cells
   * are the slot's, which lie in the refined zone).
   */
  void
  check_notch_refinement(meshfrac_test::Log                 &log,
                         const Geometry::GeometryParameters &geometry)
  {
    const std::string msh = "refined.msh";
    run_on_root(MPI_COMM_WORLD,
                [&]() { Geometry::write_notched_tube_mesh(geometry, msh); });
    parallel::distributed::Triangulation<3> coarse(MPI_COMM_WORLD),
      refined(MPI_COMM_WORLD);
    Geometry::read_background_mesh(msh, coarse);
    Geometry::read_background_mesh(msh, refined);
    Geometry::GeometryParameters once = geometry;
    once.notch_refinement_levels      = 1;
    Geometry::refine_near_notch(once, refined);
    const auto before = Geometry::measure_mesh(coarse);
    const auto after  = Geometry::measure_mesh(refined);
    log << "notch refinement: " << before.n_cells << " -> " << after.n_cells
        << " cells, smallest diameter ratio "
        << after.min_cell_diameter / before.min_cell_diameter << '\n';
    log.check((after.n_cells - before.n_cells) % 7 == 0 &&
                after.n_cells > before.n_cells,
              "refined cells become 8");
    log.check(std::abs(after.min_cell_diameter / before.min_cell_diameter -
                       0.5) < 1e-12,
              "the smallest cells are halved");
    bool same =
      std::abs(after.material_volume / before.material_volume - 1) < 1e-12;
    for (const auto &[id, area] : before.boundary_areas)
      same = same && std::abs(after.boundary_areas.at(id) / area - 1) < 1e-12;
    log.check(same, "refinement keeps the volume and the boundary areas");
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;

  // A: the experiment's tube cross-section with the 1 inch notch, shortened,
  // uniform mesh.
  Geometry::GeometryParameters a;
  a.tube_length             = 0.08;
  a.notch_axial_position    = 0.04;
  a.cell_size               = 2e-3;
  a.cells_through_thickness = 2;
  a.far_field_cell_size     = 0;
  check_geometry(log, "A", a);

  // B: thicker wall, deeper and wider 2 inch notch off-centre, three layers,
  // two cells across the slot, axially graded mesh.
  Geometry::GeometryParameters b;
  b.outer_diameter          = 0.05;
  b.wall_thickness          = 0.002;
  b.tube_length             = 0.2;
  b.notch_length            = 0.0508;
  b.notch_depth             = 0.0012;
  b.notch_width             = 0.0008;
  b.notch_axial_position    = 0.07;
  b.cells_through_thickness = 3;
  b.cells_across_notch      = 2;
  b.cell_size               = 2.5e-3;
  b.far_field_cell_size     = 1e-2;
  b.grading_ratio           = 1.3;
  b.refined_zone_length     = 0.01;
  check_geometry(log, "B", b);

  check_notch_refinement(log, a);

  // C: no notch at all.
  Geometry::GeometryParameters c = a;
  c.notch_length                 = 0;
  check_geometry(log, "C", c);

  return log.status();
}
