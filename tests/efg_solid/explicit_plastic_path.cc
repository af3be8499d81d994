// The plastic stress at the points of the EFG explicit system along a
// homogeneous path (issue 22), against the material point driver
// (meshfrac-material's uniaxial strain path with a superposed spin), as
// shell_plastic_stretch does for the shell.
//
// A 4 x 2 x 2 mm box (cells of 1 mm, particles on the vertices, support
// factor 2) of Al 6061-T6 with the default constants and adiabatic heating
// is driven through F(t) = Q(omega t) diag(exp(eps(t)), 1, 1): uniaxial
// true strain eps at the rate 100 1/s to 0.05 (plastic from
// eps = sigma0 / (2 G) = 0.0053 on, rate-independent; the mean stress grows
// with the bulk modulus to 3.3 GPa, which the J2 flow does not feel: the
// path tests the update, it is not a realistic state) with a rigid spin
// about e3 at omega = (pi / 6) / 0.5 ms, 30 degrees in all, in the driver's
// 1000 equal steps. The coefficients of every step
// are the field u = (F - I) X at the particles, which the linear MLS basis
// reproduces exactly, and EFGExplicitSystem::compute_forces() makes the
// material update of its points (the time integration is not part of this
// test: the explicit_* tests check it). Both material models (Zhou
// viscoplastic and rate-independent J2) and both integrations (cell Gauss
// and particles) are run.
//
// The system and the driver call the same MaterialModel with the same
// F_n, F_{n+1} and time step, so the co-rotated Cauchy stress Q^T sigma Q
// at every point must equal the driver's up to the round-off of the MLS
// gradient: F at a point differs from the exact one by ~1e-15 (the linear
// reproduction identities of efg_mls_identities, 1e-14 relative observed),
// which moves the stress by ~E 1e-15 = 1e-4 Pa per step; a stable return
// mapping does not amplify it, and over 1000 steps of round-off of random
// sign it stays far below the bound 1e-8 sigma0 = 2.75 Pa. Likewise the
// equivalent plastic strain to 1e-10, and the plastic work of the system
// (sum of the points' increments times their weights) equals the driver's
// work per unit volume times the box volume (the weights sum to it) to
// 1e-8 (observed: 6e-13 sigma0, 1e-15, 1e-13). What the comparison
// catches: F of the previous step or a wrong time step in the update (the
// stress lags by (lambda + 2 mu) 5e-5 = 5 MPa elastically, by
// sigma (2^(1/m) - 1) = 3 MPa plastically for m = 100), a transposed
// gradient (with the spin, F^T rotates the other way: stresses off by
// ~sigma sin(60 deg)), a state that is not kept per point, a wrong weight.
// Same output on 1 and 2 ranks (the printed stresses are the driver's and
// the means over the points, to 3 decimals in MPa).

#include "efg_system_test_tools.h"
#include "tests.h"

#include <algorithm>
#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/physics/transformations.h>
#include <iomanip>
#include <iostream>
#include <meshfrac/material/material_point_driver.h>
#include <string>

using namespace dealii;
using namespace meshfrac;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;
  const MPI_Comm                   comm = MPI_COMM_WORLD;

  const double                            L = 0.004, W = 0.002;
  parallel::distributed::Triangulation<3> tria(comm);
  GridGenerator::subdivided_hyper_rectangle(tria,
                                            {4, 2, 2},
                                            Point<3>(),
                                            Point<3>(L, W, W));
  const double volume = L * W * W;

  Material::LoadingPathParameters path;
  path.type          = Material::LoadingPathParameters::Type::uniaxial_strain;
  path.strain_rate   = 100;
  path.final_strain  = 0.05;
  path.adiabatic     = true;
  path.n_steps       = 1000;
  path.rotation_rate = M_PI / 6 / (path.final_strain / path.strain_rate);
  const double time_step = path.final_strain / path.strain_rate / path.n_steps;
  const std::vector<unsigned int> printed = {40, 200, 400, 1000};

  using Model = Material::MaterialParameters::Model;
  for (const auto &[model_name, model] :
       {std::make_pair("Zhou viscoplastic", Model::zhou_viscoplastic),
        std::make_pair("rate-independent J2", Model::rate_independent_j2)})
    {
      Material::MaterialParameters material;
      material.model      = model;
      const double sigma0 = material.yield_stress;
      const auto   reference =
        Material::MaterialPointDriver(material, path).run();

      for (const std::string integration : {"cell Gauss", "particles"})
        {
          EFG::EFGParameters efg;
          efg.integration =
            EFG::EFGParameters::integration_names().parse(integration);
          const auto system = meshfrac_test::make_system(tria, efg, material);
          TimeIntegration::DistributedVector u, v, f_int, f_ext;
          for (auto *vector : {&u, &v, &f_int, &f_ext})
            system->initialize_vector(*vector);

          log << model_name << ", " << integration << " ("
              << Utilities::MPI::sum(system->n_local_points(), comm)
              << " points):\n";
          double stress_error = 0, plastic_error = 0, plastic_work = 0;
          for (unsigned int n = 1; n <= path.n_steps; ++n)
            {
              const double       time = n * time_step;
              const Tensor<2, 3> Q =
                Physics::Transformations::Rotations::rotation_matrix_3d(
                  Point<3>(0, 0, 1), path.rotation_rate * time);
              Tensor<2, 3> stretch = unit_symmetric_tensor<3>();
              stretch[0][0] = std::exp(path.final_strain * n / path.n_steps);
              const Tensor<2, 3> F = Q * stretch;
              meshfrac_test::set_field(*system, u, [&](const Point<3> &X) {
                return (F - unit_symmetric_tensor<3>()) * X;
              });
              system->compute_forces(
                time, time_step, u, v, f_int, f_ext, plastic_work);

              const auto  &expected = reference[n];
              Tensor<2, 3> sum;
              double       sum_plastic = 0;
              unsigned int n_points    = 0;
              for (unsigned int q = 0; q < system->n_local_points(); ++q)
                if (system->is_active(q))
                  {
                    const Tensor<2, 3> sigma =
                      transpose(Q) * system->cauchy_stress(q) * Q;
                    const double epsbar = system->equivalent_plastic_strain(q);
                    stress_error        = meshfrac_test::nan_max(
                      stress_error,
                      (sigma - Tensor<2, 3>(expected.cauchy_stress)).norm() /
                        sigma0);
                    plastic_error = meshfrac_test::nan_max(
                      plastic_error,
                      std::abs(epsbar - expected.equivalent_plastic_strain));
                    sum += sigma;
                    sum_plastic += epsbar;
                    ++n_points;
                  }
              if (std::find(printed.begin(), printed.end(), n) != printed.end())
                {
                  const double points =
                    Utilities::MPI::sum(static_cast<double>(n_points), comm);
                  const Tensor<2, 3> mean =
                    Utilities::MPI::sum(sum, comm) / points;
                  log << std::fixed << std::setprecision(3) << "  true strain "
                      << expected.strain << ": sigma_11, sigma_22 [MPa] mean "
                      << 1e-6 * mean[0][0] << ", " << 1e-6 * mean[1][1]
                      << ", driver " << 1e-6 * expected.cauchy_stress[0][0]
                      << ", " << 1e-6 * expected.cauchy_stress[1][1]
                      << "; plastic strain [%] mean "
                      << 100 * Utilities::MPI::sum(sum_plastic, comm) / points
                      << ", driver " << 100 * expected.equivalent_plastic_strain
                      << '\n';
                }
            }
          stress_error = meshfrac_test::nan_max_over_ranks(stress_error, comm);
          plastic_error =
            meshfrac_test::nan_max_over_ranks(plastic_error, comm);
          const double driver_work = reference.back().plastic_work * volume;
          log << std::setprecision(4) << "  plastic work [mJ]: system "
              << 1e3 * plastic_work << ", driver " << 1e3 * driver_work << '\n';
          log.check(reference.back().equivalent_plastic_strain > 0.01,
                    "the path is plastic");
          log.check(stress_error < 1e-8,
                    "co-rotated stress at every point equals the driver's "
                    "(1e-8 sigma0) at every step");
          log.check(plastic_error < 1e-10,
                    "equivalent plastic strain equals the driver's (1e-10)");
          log.check(std::abs(plastic_work / driver_work - 1) < 1e-8,
                    "plastic work equals the driver's times the volume (1e-8)");
          std::cout << model_name << ", " << integration
                    << ": largest stress difference / sigma0 " << stress_error
                    << ", plastic strain " << plastic_error << ", plastic work "
                    << plastic_work / driver_work - 1 << '\n';
        }
    }
  return log.status();
}
