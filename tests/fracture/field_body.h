// A CrackableBody that is only a displacement field, for the tests of the
// crack-tip model (CrackTipPropagation reads nothing else of a body).
#ifndef meshfrac_tests_fracture_field_body_h
#define meshfrac_tests_fracture_field_body_h

#include <functional>
#include <meshfrac/fracture/crackable_body.h>
#include <optional>
#include <stdexcept>

namespace meshfrac_test
{
  using namespace dealii;

  /// A body whose displacement at a reference point is field(X) (no value:
  /// outside the body).
  class FieldBody : public meshfrac::Fracture::CrackableBody
  {
  public:
    /// The body of @p field.
    explicit FieldBody(
      std::function<std::optional<Tensor<1, 3>>(const Point<3> &)> field)
      : field(std::move(field))
    {
    }

    std::vector<std::optional<Tensor<1, 3>>>
    displacements_at(const std::vector<Point<3>> &points) const override
    {
      std::vector<std::optional<Tensor<1, 3>>> u;
      for (const Point<3> &x : points)
        u.push_back(field(x));
      return u;
    }

    // The rest of the interface is not read by CrackTipPropagation.
    const meshfrac::EFG::ParticleSet<3> &
    particles() const override
    {
      throw std::logic_error("not a discretised body");
    }
    const meshfrac::EFG::NeighbourSearch<3> &
    neighbour_search() const override
    {
      throw std::logic_error("not a discretised body");
    }
    double
    particle_mass(unsigned int) const override
    {
      return 0;
    }
    Tensor<1, 3>
    particle_displacement(unsigned int) const override
    {
      return {};
    }
    void
    add_particle_forces(
      std::function<void(std::vector<Tensor<1, 3>> &)>,
      std::function<meshfrac::Fracture::ParticleForceEnergy()>) override
    {
    }
    double
    material_volume() const override
    {
      return 0;
    }
    unsigned int
    n_local_points() const override
    {
      return 0;
    }
    const Point<3> &
    reference_point(unsigned int) const override
    {
      return origin;
    }
    double
    point_weight(unsigned int) const override
    {
      return 0;
    }
    bool
    points_are_particles() const override
    {
      return false;
    }
    bool
    is_active(unsigned int) const override
    {
      return true;
    }
    void
    deactivate(unsigned int) override
    {
    }
    SymmetricTensor<2, 3>
    cauchy_stress(unsigned int) const override
    {
      return {};
    }
    const Tensor<2, 3> &
    deformation_gradient(unsigned int) const override
    {
      return identity;
    }
    double
    equivalent_plastic_strain(unsigned int) const override
    {
      return 0;
    }
    double
    support_radius_at(unsigned int) const override
    {
      return 0;
    }
    Tensor<1, 3>
    point_displacement(unsigned int) const override
    {
      return {};
    }
    std::vector<SymmetricTensor<2, 3>>
    smoothed_stresses() const override
    {
      return {};
    }
    unsigned int
    rebuild_near(const std::vector<BoundingBox<3>> &, double) override
    {
      return 0;
    }

  private:
    std::function<std::optional<Tensor<1, 3>>(const Point<3> &)> field;
    Point<3>                                                     origin;
    Tensor<2, 3> identity = unit_symmetric_tensor<3>();
  };
} // namespace meshfrac_test

#endif
