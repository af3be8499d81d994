// The independent energy account catches a wrong force law that the work
// balance cannot see (doc/theory.md section 1.6, doc/verification.md).
//
// With central differences the work balance K + W_int - W_ext stays at a
// bounded shadow term for ANY force law, because W_int is the trapezoidal
// work of whatever internal force the system returns. The account compares
// K + E_stored + W_p + E_separation with W_ext, where E_stored is the
// elastic energy of the points' stresses (tau : C^-1 : tau / 2 per unit
// volume, plus the stabilisation energy of nodal integration), W_p the
// points' own plastic increments and E_separation the stored energy of the
// points at their deactivation: a stress update that does not derive from
// the stored energy breaks it.
//
// Set-up: a free aluminium bar 20 x 5 x 2 mm (16 x 4 x 2 cells, EFG cell
// Gauss integration unless said), started in its first free-free
// longitudinal mode, v_x = v0 cos(pi x / L) (u = 0), so that kinetic and
// stored energy exchange every half period T/2 = L / c_bar = 3.9 us; two
// periods, no load, Courant factor 0.25 (the work balance's shadow term,
// O(dt^2), is then 0.04% of the peak energy instead of 0.15% at 0.5).
// Cases:
//  1. elastic, v0 = 5 m/s (strain amplitude v0 / c_bar = 1e-3);
//  2. the same with a stress update 1% stiffer than the model the account
//     uses (the update's stress increment times 1.01): the work balance
//     still holds, the account must fail;
//  3. Zhou viscoplastic, v0 = 30 m/s (strain amplitude 1.5 x the yield
//     strain): plastic work a third of the peak energy;
//  4. elastic, the points of a 2.5 mm slab at mid-length deactivated at
//     t = T/4 (strain at its peak there): their stored energy goes into the
//     separation energy;
//  5. elastic with the stabilised nodal integration (the stabilisation
//     energy is part of E_stored);
//  6. case 4 with nodal integration: the slab's particles deactivated,
//     then rebuild_near() with no new obstacle, which the fracture model
//     calls after every insertion of facets and which brings the
//     stabilisation's diagonal up to date (the points' stabilisation
//     energy goes to the separation energy too).
//
// Tolerance: 0.25% of the peak energy on the account and on the work
// balance. Why a consistent law stays well below it: for an elastic step
// the trapezoidal work of a linear force equals the change of its quadratic
// energy exactly, so the account shares the work balance's shadow term
// (measured 0.037%; it falls as dt^2: 0.148% at Courant 0.5, 0.009% at
// 0.125) and the hypoelastic update's departure from a potential is below
// it even at 1.2% strain (0.149% at v0 = 60 m/s and Courant 0.5, the same
// as at 5 m/s). With plasticity the backward-Euler booking of W_p adds an
// O(dt) term and the thermal expansion work of the plastic heating
// (3 p alpha dT, not in the account) a small one: measured for Zhou at
// v0 = 30 m/s 0.28% and 0.14% at Courant 0.5 and 0.25 (0.22% and 0.075%
// with the thermal expansion set to zero); at
// v0 = 60 m/s (plastic work 85% of the peak) the account converges to about
// 0.3% of the peak energy as dt -> 0 (0.64%, 0.41%, 0.32%), which is the
// thermal expansion work: with Taylor-Quinney 0 the rate-independent J2
// case converges to 0 (0.40%, 0.17%, 0.08%). Why it catches an error: the
// 1% stiffer update makes tau : C^-1 : tau / 2 exceed the work by 1% of
// E_stored, up to 1% of the peak energy at the strain peaks: four times the
// bound (measured 1.03%).
// The numbers are printed in percent of the peak energy (pinned to 1e-4 %
// by numdiff's absolute 1e-6).
//
// Same output on 1 and 2 ranks.

#include "../tests.h"
#include "efg_system_test_tools.h"

#include <algorithm>
#include <cmath>
#include <deal.II/grid/grid_generator.h>
#include <iomanip>
#include <meshfrac/time_integration/central_difference.h>

namespace
{
  using namespace dealii;
  using meshfrac::Material::MaterialModel;
  using meshfrac::Material::MaterialParameters;
  using meshfrac::Material::MaterialPointState;

  constexpr double length = 20e-3, width = 5e-3, thickness = 2e-3;

  /**
   * A model whose stress update is 1% stiffer than @p inner's, while its
   * stored energy is @p inner's: a wrong update the work balance cannot see.
   */
  class StifferUpdate : public MaterialModel
  {
  public:
    explicit StifferUpdate(std::unique_ptr<MaterialModel> inner)
      : inner(std::move(inner))
    {}

    void
    update(double                                   time_step,
           const ArrayView<const Tensor<2, 3>>     &old_deformation,
           const ArrayView<const Tensor<2, 3>>     &new_deformation,
           const ArrayView<MaterialPointState>     &states,
           const ArrayView<Tensor<2, 3>>           &stress,
           const ArrayView<double> &plastic_work_increment) const override
    {
      std::vector<SymmetricTensor<2, 3>> old_stress;
      for (const MaterialPointState &state : states)
        old_stress.push_back(state.kirchhoff_stress);
      inner->update(time_step,
                    old_deformation,
                    new_deformation,
                    states,
                    stress,
                    plastic_work_increment);
      for (unsigned int q = 0; q < states.size(); ++q)
        {
          SymmetricTensor<2, 3> &tau = states[q].kirchhoff_stress;
          tau = old_stress[q] + 1.01 * (tau - old_stress[q]);
          stress[q] =
            Tensor<2, 3>(tau) * transpose(invert(new_deformation[q]));
        }
    }
    double
    stored_energy_density(const MaterialPointState &state) const override
    {
      return inner->stored_energy_density(state);
    }
    MaterialPointState
    initial_state() const override
    {
      return inner->initial_state();
    }
    double
    dilatational_wave_speed(double temperature) const override
    {
      return inner->dilatational_wave_speed(temperature);
    }
    double
    max_dilatational_wave_speed(
      const ArrayView<const MaterialPointState> &states) const override
    {
      return inner->max_dilatational_wave_speed(states);
    }
    double
    density() const override
    {
      return inner->density();
    }

  private:
    const std::unique_ptr<MaterialModel> inner;
  };

  struct Case
  {
    std::string               name;
    MaterialParameters::Model model;
    double                    velocity;
    bool                      stiffer_update = false;
    bool                      deactivate     = false;
    bool                      nodal          = false;
  };

  struct Result
  {
    double work_error = 0, account_error = 0, plastic = 0, separation = 0;
  };

  Result
  run(const Case &c)
  {
    parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
    GridGenerator::subdivided_hyper_rectangle(tria,
                                              {16, 4, 2},
                                              Point<3>(),
                                              Point<3>(length,
                                                       width,
                                                       thickness));
    meshfrac::EFG::EFGParameters efg;
    efg.integration =
      c.nodal ? meshfrac::EFG::EFGParameters::Integration::particles :
                meshfrac::EFG::EFGParameters::Integration::cell_gauss;
    MaterialParameters material;
    material.model = c.model;
    std::unique_ptr<MaterialModel> model =
      meshfrac::Material::create_material_model(material);
    if (c.stiffer_update)
      model = std::make_unique<StifferUpdate>(std::move(model));
    meshfrac::EFGSolid::EFGExplicitSystem system(
      tria,
      efg,
      nullptr,
      std::move(model),
      std::make_unique<meshfrac_test::NoPressure>(),
      false,
      0);
    const double v0 = c.velocity;
    system.set_initial_velocity([v0](const Point<3> &x) {
      return Tensor<1, 3>({v0 * std::cos(numbers::PI * x[0] / length), 0., 0.});
    });

    const double bar_speed =
      std::sqrt(material.youngs_modulus / material.density);
    const double period = 2 * length / bar_speed;
    meshfrac::TimeIntegration::CentralDifference::Settings settings;
    settings.end_time       = 2 * period;
    settings.courant_factor = 0.25;
    meshfrac::TimeIntegration::CentralDifference integrator(system, settings);

    Result result;
    bool   deactivated = false;
    integrator.run(
      [&](const meshfrac::TimeIntegration::CentralDifference::StepInfo &info) {
        if (c.deactivate && !deactivated && info.time >= 0.25 * period)
          {
            for (unsigned int q = 0; q < system.n_local_points(); ++q)
              if (std::abs(system.reference_point(q)[0] - 0.5 * length) <
                  1.25e-3)
                system.deactivate(q);
            if (c.nodal)
              system.rebuild_near({}, 0);
            deactivated = true;
          }
        meshfrac::TimeIntegration::EnergyBalance balance = info.energy;
        balance.state = system.state_energy();
        result.work_error =
          meshfrac_test::nan_max(result.work_error, balance.relative_error());
        result.account_error =
          meshfrac_test::nan_max(result.account_error,
                                 balance.relative_account_error());
        result.plastic    = balance.plastic / balance.peak;
        result.separation = balance.state.separation / balance.peak;
      });
    return result;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;
  using Model = MaterialParameters::Model;

  constexpr double tolerance = 2.5e-3;
  const Case       cases[]   = {
    {"elastic", Model::elastic, 5},
    {"elastic, 1% stiffer update", Model::elastic, 5, true},
    {"Zhou", Model::zhou_viscoplastic, 30},
    {"elastic, slab deactivated", Model::elastic, 5, false, true},
    {"elastic, nodal integration", Model::elastic, 5, false, false, true},
    {"elastic, slab deactivated, nodal integration",
     Model::elastic,
     5,
     false,
     true,
     true}};

  log << std::fixed << std::setprecision(4);
  for (const Case &c : cases)
    {
      const Result r = run(c);
      log << c.name << ": max work balance error " << 100 * r.work_error
          << "%, max account error " << 100 * r.account_error
          << "%, plastic work " << 100 * r.plastic << "%, separation "
          << 100 * r.separation << "% of the peak energy\n";
      log.check(r.work_error < tolerance,
                c.name + ": the work balance holds (it holds for any law)");
      if (c.stiffer_update)
        log.check(r.account_error > tolerance,
                  c.name + ": the account fails (the error is caught)");
      else
        log.check(r.account_error < tolerance,
                  c.name + ": the account holds within 0.25% of the peak");
      if (c.model == Model::zhou_viscoplastic)
        log.check(r.plastic > 0.05, c.name + ": plastic work above 5%");
      if (c.deactivate)
        log.check(r.separation > 4 * tolerance,
                  c.name + ": separation energy above 4 x the tolerance "
                           "(the account would fail without it)");
    }
  return log.status();
}
