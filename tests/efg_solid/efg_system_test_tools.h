#ifndef meshfrac_tests_efg_system_test_tools_h
#define meshfrac_tests_efg_system_test_tools_h

// Helpers of the tests that drive EFGExplicitSystem directly (without
// Simulation): a system with no load, and setting the coefficients to a
// field.

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/distributed/tria.h>
#include <memory>
#include <meshfrac/efg/visibility.h>
#include <meshfrac/efg_solid/efg_explicit_system.h>
#include <meshfrac/loading/pressure_history.h>
#include <meshfrac/material/material_model.h>

namespace meshfrac_test
{
  /// No load.
  class NoPressure : public meshfrac::Loading::PressureHistory
  {
  public:
    double
    pressure(double, double) const override
    {
      return 0;
    }
  };

  /**
   * An EFGExplicitSystem on @p tria with the EFG parameters @p efg, the
   * material @p material, no load, free ends, the obstacles of
   * @p visibility (none if null; it must outlive the system).
   */
  inline std::unique_ptr<meshfrac::EFGSolid::EFGExplicitSystem>
  make_system(const dealii::parallel::distributed::Triangulation<3> &tria,
              const meshfrac::EFG::EFGParameters                    &efg,
              const meshfrac::Material::MaterialParameters          &material,
              const meshfrac::EFG::Visibility<3> *visibility = nullptr)
  {
    return std::make_unique<meshfrac::EFGSolid::EFGExplicitSystem>(
      tria,
      efg,
      visibility,
      meshfrac::Material::create_material_model(material),
      std::make_unique<NoPressure>(),
      false,
      0);
  }

  /// make_system() with the elastic model (default aluminium).
  inline std::unique_ptr<meshfrac::EFGSolid::EFGExplicitSystem>
  make_elastic_system(
    const dealii::parallel::distributed::Triangulation<3> &tria,
    const meshfrac::EFG::EFGParameters                    &efg,
    const meshfrac::EFG::Visibility<3>                    *visibility = nullptr)
  {
    meshfrac::Material::MaterialParameters material;
    material.model = meshfrac::Material::MaterialParameters::Model::elastic;
    return make_system(tria, efg, material, visibility);
  }

  /// Set the coefficients of the owned particles to the field @p u.
  template <typename Field>
  void
  set_field(const meshfrac::EFGSolid::EFGExplicitSystem  &system,
            meshfrac::TimeIntegration::DistributedVector &vector,
            const Field                                  &u)
  {
    const auto &particles = system.particles();
    for (unsigned int i = 0; i < particles.n_locally_owned(); ++i)
      {
        const dealii::Tensor<1, 3> value = u(particles.position(i));
        for (unsigned int c = 0; c < 3; ++c)
          vector[particles.dof(i, c)] = value[c];
      }
  }
} // namespace meshfrac_test

#endif
