#include <meshfrac/core/input_error.h>
#include <meshfrac/core/parameter_file.h>
#include <meshfrac/efg/efg_parameters.h>

namespace meshfrac
{
  namespace EFG
  {
    const ChoiceNames<EFGParameters::ParticlePlacement> &
    EFGParameters::particle_placement_names()
    {
      static const ChoiceNames<ParticlePlacement> names{
        {"mesh vertices", ParticlePlacement::mesh_vertices},
        {"cell centres", ParticlePlacement::cell_centres}};
      return names;
    }



    const ChoiceNames<EFGParameters::SupportShape> &
    EFGParameters::support_shape_names()
    {
      static const ChoiceNames<SupportShape> names{
        {"sphere", SupportShape::sphere},
        {"ellipsoid", SupportShape::ellipsoid}};
      return names;
    }



    const ChoiceNames<EFGParameters::Integration> &
    EFGParameters::integration_names()
    {
      static const ChoiceNames<Integration> names{
        {"cell Gauss", Integration::cell_gauss},
        {"particles", Integration::particles}};
      return names;
    }



    void
    EFGParameters::declare(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      prm.enter_subsection("EFG");
      {
        prm.declare_entry(
          "Support factor",
          "2.0",
          Double(),
          "Support radius of a particle = factor x local particle spacing "
          "(Support shape = sphere: the longest edge of the background cells "
          "that touch the particle; ellipsoid: the spacing in each direction "
          "of the cells). Linear MLS in 3D needs about 1.5 .. 3.");
        prm.declare_entry(
          "Support shape",
          support_shape_names().name(EFGParameters().support_shape),
          support_shape_names().pattern(),
          "sphere: a particle's support is a ball of radius Support factor x "
          "the longest edge of its cells. ellipsoid: an ellipsoid along the "
          "three edge directions of its cells (through the wall, around, "
          "along the tube) with semi-axes Support factor x the cell spacing "
          "in each direction (the largest over its cells); for cubic cells "
          "the same ball. With flat or long cells (e.g. a thick wall with few "
          "Cells through thickness) a ball holds hundreds of particles, an "
          "ellipsoid about 30 at factor 2; the run warns when a ball is "
          "expected to hold more than 200.");
        prm.declare_entry(
          "Particle placement",
          particle_placement_names().name(EFGParameters().particle_placement),
          particle_placement_names().pattern(),
          "Where the particles are: the vertices of the background mesh "
          "(volume = integral of the trilinear hat function, which partitions "
          "the material volume) or the cell centres (volume = cell volume).");
        prm.declare_entry("Quadrature order",
                          "2",
                          Integer(1, 10),
                          "Gauss points per direction in every background "
                          "cell (and boundary face, unless Face quadrature "
                          "order is set).");
        prm.declare_entry("Face quadrature order",
                          "0",
                          Integer(0, 10),
                          "Gauss points per direction on the boundary faces "
                          "(the pressure load); 0 = Quadrature order. Not "
                          "used with Integration = particles on the mesh "
                          "vertices: the pressure acts at the inner-surface "
                          "particles then.");
        prm.declare_entry(
          "Integration",
          integration_names().name(EFGParameters().integration),
          integration_names().pattern(),
          "Where the explicit solver integrates the internal force: at the "
          "Gauss points of the background cells (Quadrature order per "
          "direction), or at the particles (stabilised nodal integration: "
          "one point per particle with its volume as weight, about 5x fewer "
          "points than 2x2x2 Gauss points for a wall of 2 cells). The "
          "pressure is integrated on the boundary faces, or with particles on "
          "the mesh vertices at the inner-surface particles (each with a "
          "quarter of the area vector of its faces); a static analysis always "
          "uses the cell Gauss points.");
        prm.declare_entry(
          "Stabilisation factor",
          "0.1",
          Double(0),
          "Integration = particles: nodal integration alone leaves "
          "oscillating (non-affine) coefficient patterns that the gradient at "
          "the particles does not see. Each point adds the energy alpha M V "
          "sum_J |z_J|^2 / sum_J |X_J - X|^2, z_J = u_J - u_h(X) - Grad u_h "
          "(X_J - X) the deviation of the coefficients of its support from "
          "their linear fit, M the P-wave modulus, V the point's volume. It "
          "vanishes for linear fields (the patch test and rigid motions are "
          "not affected) and is objective; alpha is this factor.");
        prm.declare_entry(
          "Stabilisation neighbours",
          "12",
          Integer(0),
          "Integration = particles: the sum of the stabilisation energy runs "
          "over this many nearest particles of each support (the point's own "
          "particle first; ties by position); 0 = the whole support. "
          "The penalty stays zero for linear fields and rigid motions, and a "
          "point's displacement enters it through the whole fit; fewer "
          "neighbours make the step cheaper.");
        prm.declare_entry(
          "Conditioning threshold",
          "1e-8",
          Double(0),
          "Smallest reciprocal condition number of the scaled MLS moment "
          "matrix. Below it (or with fewer than dim+1 visible particles) the "
          "supports of that point are enlarged by the Fallback support "
          "factor; if that does not help the point gets Shepard functions "
          "(constant basis); a point that sees no particle is dropped. Every "
          "case is counted in the conditioning report.");
        prm.declare_entry("Fallback support factor",
                          "1.5",
                          Double(),
                          "Enlargement of the supports of an ill-conditioned "
                          "point (must be >= 1).");
        prm.declare_entry(
          "Visibility",
          "true",
          Bool(),
          "Remove a particle from the support of a point when the segment "
          "between them crosses a traction-free surface (the notch's slot, "
          "cracks).");
        prm.declare_entry(
          "Nitsche penalty",
          "100",
          Double(),
          "Dimensionless parameter beta of the symmetric Nitsche method for "
          "prescribed displacements: the penalty is beta E / h with h = "
          "volume / face area of the background cell of the boundary face "
          "(its extent normal to the face).");
        prm.declare_entry("Solver tolerance",
                          "1e-10",
                          Double(),
                          "Relative residual at which CG (AMG preconditioned) "
                          "stops in a static analysis; a solve (CG or direct) "
                          "that ends above it stops the run with an error.");
        prm.declare_entry(
          "Direct solver limit",
          "30000",
          Integer(0),
          "A static analysis with at most this many unknowns (3 per "
          "particle) is solved by a sparse direct factorisation (MUMPS, "
          "else KLU), a larger one by CG with Trilinos ML. The wide EFG "
          "stencils of a thin wall make ML coarsen poorly: CG then needs "
          "hundreds of iterations or more; spheres of hundreds of particles "
          "(flat cells, Support shape) may not converge at all, ellipsoids "
          "converge in about 80.");
      }
      prm.leave_subsection();
    }



    void
    EFGParameters::parse(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("EFG");
      {
        support_factor = prm.get_double("Support factor");
        support_shape  = support_shape_names().parse(prm.get("Support shape"));
        particle_placement =
          particle_placement_names().parse(prm.get("Particle placement"));
        quadrature_order      = prm.get_integer("Quadrature order");
        face_quadrature_order = prm.get_integer("Face quadrature order");
        integration = integration_names().parse(prm.get("Integration"));
        stabilisation_factor     = prm.get_double("Stabilisation factor");
        stabilisation_neighbours = prm.get_integer("Stabilisation neighbours");
        conditioning_threshold   = prm.get_double("Conditioning threshold");
        fallback_support_factor  = prm.get_double("Fallback support factor");
        visibility               = prm.get_bool("Visibility");
        nitsche_penalty          = prm.get_double("Nitsche penalty");
        solver_tolerance         = prm.get_double("Solver tolerance");
        direct_solver_limit      = prm.get_integer("Direct solver limit");
      }
      prm.leave_subsection();
      validate();
    }



    void
    EFGParameters::validate() const
    {
      require_input(support_factor > 1,
                    describe_entry("EFG/Support factor", support_factor) +
                      " must be larger than 1 (a support must reach the "
                      "neighbouring particles)");
      require_input(fallback_support_factor >= 1,
                    describe_entry("EFG/Fallback support factor",
                                   fallback_support_factor) +
                      " must be at least 1");
      require_input(nitsche_penalty > 0,
                    describe_entry("EFG/Nitsche penalty", nitsche_penalty) +
                      " must be positive");
      require_input(solver_tolerance > 0 && solver_tolerance < 1,
                    describe_entry("EFG/Solver tolerance", solver_tolerance) +
                      " must lie in (0, 1)");
    }
  } // namespace EFG
} // namespace meshfrac
