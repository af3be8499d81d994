// The material update is pointwise: the state a point reaches does not depend
// on the other points of the call. HypoelasticModel evaluates its tensor
// algebra on chunks of eight points at once (meshfrac::Lanes, doc/explicit.md
// "Kernels"), and the flow rule point by point; each lane must give bitwise
// what the per-point formula gives.
//
// 1. hughes_winget_increment() and von_mises_stress() on Lanes<8> equal, in
//    every lane and bitwise, the same functions on double for random
//    deformation gradients and stresses.
// 2. 19 points (two full chunks and a remainder of three) with random
//    deformation increments, prestresses near yield, plastic strains and
//    temperatures (a third of them heated by up to 200 K, so that the moduli
//    take their temperature formulas) updated by the Zhou model in one call
//    give bitwise the states, Piola-Kirchhoff stresses and plastic work of the
//    same points updated one call per point (a chunk of one lane). The
//    check covers both paths of the flow rule: at least five of the points
//    flow plastically (Delta epsbar > 1e-6) and five stay elastic (below
//    1e-12).

#include "tests.h"

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <meshfrac/core/lanes.h>
#include <meshfrac/material/incremental_kinematics.h>
#include <meshfrac/material/material_model.h>
#include <random>
#include <vector>

using namespace meshfrac::Material;
using dealii::SymmetricTensor;
using dealii::Tensor;
using Chunk = meshfrac::Lanes<8>;

namespace
{
  /// Identity plus random entries of size @p size.
  Tensor<2, 3>
  random_deformation(std::mt19937 &random, const double size)
  {
    std::uniform_real_distribution<double> entry(-size, size);
    Tensor<2, 3> F(dealii::unit_symmetric_tensor<3>());
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        F[i][j] += entry(random);
    return F;
  }

  /// A random symmetric stress with entries up to @p size.
  SymmetricTensor<2, 3>
  random_stress(std::mt19937 &random, const double size)
  {
    std::uniform_real_distribution<double> entry(-size, size);
    SymmetricTensor<2, 3>                  stress;
    for (unsigned int k = 0; k < 6; ++k)
      stress.access_raw_entry(k) = entry(random);
    return stress;
  }

  /// Whether two tensors hold bitwise the same entries.
  template <int rank>
  bool
  same(const Tensor<rank, 3> &a, const Tensor<rank, 3> &b)
  {
    for (unsigned int k = 0; k < Tensor<rank, 3>::n_independent_components; ++k)
      {
        const auto index = Tensor<rank, 3>::unrolled_to_component_indices(k);
        if (!(a[index] == b[index]))
          return false;
      }
    return true;
  }
} // namespace

int
main()
{
  meshfrac_test::Log log;
  std::mt19937       random(20261224);

  // 1. The kinematics and the equivalent stress lane by lane.
  {
    Tensor<2, 3>                 old_F[8], new_F[8];
    SymmetricTensor<2, 3>        stress[8];
    Tensor<2, 3, Chunk>          old_lanes, new_lanes;
    SymmetricTensor<2, 3, Chunk> stress_lanes;
    for (unsigned int lane = 0; lane < 8; ++lane)
      {
        old_F[lane] = random_deformation(random, 0.3);
        new_F[lane] = old_F[lane] + random_deformation(random, 0.01) -
                      Tensor<2, 3>(dealii::unit_symmetric_tensor<3>());
        stress[lane] = random_stress(random, 3e8);
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            {
              old_lanes[i][j].set(lane, old_F[lane][i][j]);
              new_lanes[i][j].set(lane, new_F[lane][i][j]);
            }
        for (unsigned int k = 0; k < 6; ++k)
          stress_lanes.access_raw_entry(k).set(
            lane, stress[lane].access_raw_entry(k));
      }
    const IncrementalKinematics<Chunk> chunk =
      hughes_winget_increment(old_lanes, new_lanes);
    const Chunk von_mises       = von_mises_stress(stress_lanes);
    bool        kinematics_same = true, von_mises_same = true;
    for (unsigned int lane = 0; lane < 8; ++lane)
      {
        const IncrementalKinematics<double> point =
          hughes_winget_increment(old_F[lane], new_F[lane]);
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            kinematics_same =
              kinematics_same &&
              chunk.rotation[i][j][lane] == point.rotation[i][j] &&
              chunk.strain_increment[i][j][lane] ==
                point.strain_increment[i][j];
        von_mises_same =
          von_mises_same && von_mises[lane] == von_mises_stress(stress[lane]);
      }
    log.check(kinematics_same,
              "Hughes-Winget on 8 lanes is bitwise the per-point increment");
    log.check(von_mises_same,
              "von Mises stress on 8 lanes is bitwise the per-point one");
  }

  // 2. One call for 19 points against one call per point.
  {
    const MaterialParameters               zhou;
    const std::unique_ptr<MaterialModel>   model = create_material_model(zhou);
    const unsigned int                     n_points = 19;
    std::vector<Tensor<2, 3>>              old_F(n_points), new_F(n_points);
    std::vector<MaterialPointState>        initial(n_points);
    std::uniform_real_distribution<double> unit(0, 1);
    for (unsigned int q = 0; q < n_points; ++q)
      {
        // Odd points loaded beyond yield, even ones well inside it.
        const bool loaded = q % 2 == 1;
        old_F[q]          = random_deformation(random, 0.05);
        new_F[q] = old_F[q] + random_deformation(random, loaded ? 4e-3 : 1e-5) -
                   Tensor<2, 3>(dealii::unit_symmetric_tensor<3>());
        initial[q] = model->initial_state();
        initial[q].kirchhoff_stress =
          random_stress(random, loaded ? 2.5e8 : 3e7);
        initial[q].equivalent_plastic_strain = q % 2 == 0 ? 0 : unit(random);
        if (q % 3 == 0)
          initial[q].temperature += 200 * unit(random);
      }

    std::vector<MaterialPointState> together = initial, alone = initial;
    std::vector<Tensor<2, 3>> stress_together(n_points), stress_alone(n_points);
    std::vector<double>       work_together(n_points), work_alone(n_points);
    const double              time_step = 5e-8;
    model->update(
      time_step, old_F, new_F, together, stress_together, work_together);
    for (unsigned int q = 0; q < n_points; ++q)
      model->update(time_step,
                    {&old_F[q], 1},
                    {&new_F[q], 1},
                    {&alone[q], 1},
                    {&stress_alone[q], 1},
                    {&work_alone[q], 1});

    bool         same_states = true;
    unsigned int n_plastic = 0, n_elastic = 0;
    for (unsigned int q = 0; q < n_points; ++q)
      {
        same_states = same_states &&
                      same(Tensor<2, 3>(together[q].kirchhoff_stress),
                           Tensor<2, 3>(alone[q].kirchhoff_stress)) &&
                      same(stress_together[q], stress_alone[q]) &&
                      together[q].equivalent_plastic_strain ==
                        alone[q].equivalent_plastic_strain &&
                      together[q].temperature == alone[q].temperature &&
                      work_together[q] == work_alone[q];
        if (together[q].equivalent_plastic_strain -
              initial[q].equivalent_plastic_strain >
            1e-6)
          ++n_plastic;
        if (together[q].equivalent_plastic_strain -
              initial[q].equivalent_plastic_strain <
            1e-12)
          ++n_elastic;
      }
    log << "points that flow: " << n_plastic << ", elastic: " << n_elastic
        << " of " << n_points << '\n';
    log.check(same_states,
              "19 points in one call are bitwise 19 calls of one point");
    log.check(n_plastic >= 5 && n_elastic >= 5,
              "at least five points flow plastically and five stay elastic");
  }
  return log.status();
}
