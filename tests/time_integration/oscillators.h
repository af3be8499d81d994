#ifndef meshfrac_tests_time_integration_oscillators_h
#define meshfrac_tests_time_integration_oscillators_h

// Independent oscillators m_i u_i'' + k_i u_i = F_i H(t) as an
// ExplicitSystem, distributed over the MPI ranks: the closed-form system of
// the time_integration tests.

#include <algorithm>
#include <cmath>
#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <meshfrac/time_integration/explicit_system.h>

namespace meshfrac_test
{
  /// n oscillators: mass 1 + i/n, stiffness (1 + i)^2, force 1 + i (SI units).
  class Oscillators : public meshfrac::TimeIntegration::ExplicitSystem
  {
  public:
    /// The vector type of the integrator.
    using Vector = meshfrac::TimeIntegration::DistributedVector;

    /// @p n oscillators over the ranks of MPI_COMM_WORLD.
    explicit Oscillators(const unsigned int n)
      : n(n)
    {
      const unsigned int ranks =
        dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
      const unsigned int rank =
        dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
      owned = dealii::IndexSet(n);
      owned.add_range(rank * n / ranks, (rank + 1) * n / ranks);
      initialize_vector(mass);
      for (const auto i : owned)
        mass[i] = this->mass_of(i);
    }

    double
    mass_of(const unsigned int i) const
    {
      return 1 + double(i) / n;
    }
    double
    stiffness_of(const unsigned int i) const
    {
      return (1. + i) * (1. + i);
    }
    double
    force_of(const unsigned int i) const
    {
      return 1. + i;
    }
    double
    omega_of(const unsigned int i) const
    {
      return std::sqrt(stiffness_of(i) / mass_of(i));
    }

    void
    initialize_vector(Vector &vector) const override
    {
      vector.reinit(owned, MPI_COMM_WORLD);
    }
    const Vector &
    lumped_mass() const override
    {
      return mass;
    }
    void
    compute_forces(const double,
                   const double,
                   const Vector &u,
                   const Vector &,
                   Vector &f_int,
                   Vector &f_ext,
                   double &plastic_work) override
    {
      for (const auto i : owned)
        {
          f_int[i] = stiffness_of(i) * u[i];
          f_ext[i] = force_of(i);
        }
      plastic_work = 0;
      displacement = u;
    }
    /// The springs' energy k u^2 / 2 at the last compute_forces().
    meshfrac::TimeIntegration::StateEnergy
    state_energy() const override
    {
      double local = 0;
      for (const auto i : owned)
        local += 0.5 * stiffness_of(i) * displacement[i] * displacement[i];
      return {dealii::Utilities::MPI::sum(local, MPI_COMM_WORLD), 0.};
    }
    void
    apply_constraints(Vector &) const override
    {
    }
    double
    stable_time_step() const override
    {
      double largest = 0;
      for (unsigned int i = 0; i < n; ++i)
        largest = std::max(largest, omega_of(i));
      return 2 / largest;
    }

    const unsigned int n;
    dealii::IndexSet   owned;
    Vector             mass, displacement;
  };
} // namespace meshfrac_test

#endif
