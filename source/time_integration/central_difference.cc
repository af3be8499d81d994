#include <cmath>
#include <meshfrac/time_integration/central_difference.h>
#include <sstream>
#include <stdexcept>

namespace meshfrac
{
  namespace TimeIntegration
  {
    CentralDifference::CentralDifference(ExplicitSystem &system,
                                         const Settings &settings)
      : system(system)
      , settings(settings)
    {
      for (DistributedVector *vector :
           {&u, &v, &a, &f_int, &f_ext, &f_int_old, &f_ext_old, &du})
        system.initialize_vector(*vector);
    }



    void
    CentralDifference::compute_acceleration()
    {
      const DistributedVector &mass = system.lumped_mass();
      for (unsigned int i = 0; i < a.locally_owned_size(); ++i)
        {
          const double m = mass.local_element(i);
          a.local_element(i) =
            m > 0 ? (f_ext.local_element(i) - f_int.local_element(i)) / m : 0.;
        }
      system.apply_constraints(a);
    }



    double
    CentralDifference::kinetic_energy() const
    {
      const DistributedVector &mass  = system.lumped_mass();
      double                   local = 0;
      for (unsigned int i = 0; i < v.locally_owned_size(); ++i)
        local +=
          mass.local_element(i) * v.local_element(i) * v.local_element(i);
      return 0.5 * dealii::Utilities::MPI::sum(local, v.get_mpi_communicator());
    }



    void
    CentralDifference::check_stability() const
    {
      const double       norms = u.l2_norm() + v.l2_norm();
      std::ostringstream message;
      if (!std::isfinite(norms) || !std::isfinite(energy.kinetic) ||
          !std::isfinite(energy.internal))
        message << "the solution is not finite";
      // The first steps are not checked: the start-up error of the
      // trapezoidal works is O(1) relative to the energy of a few steps.
      else if (step < settings.unchecked_steps)
        return;
      else if (energy.relative_error() > settings.energy_error_limit)
        message << "the energy balance error " << energy.relative_error()
                << " (relative to the peak energy " << energy.peak
                << " J) exceeds Explicit dynamics/Energy error limit = "
                << settings.energy_error_limit;
      else if (energy.relative_stored_energy() < -settings.energy_error_limit)
        message << "the stored energy (internal minus plastic work) is "
                   "negative, "
                << energy.relative_stored_energy() << " of the peak energy "
                << energy.peak
                << " J, beyond Explicit dynamics/Energy error limit = "
                << settings.energy_error_limit;
      else
        return;
      message << " at step " << step << ", time " << time << " (kinetic energy "
              << energy.kinetic << ", internal " << energy.internal
              << ", external " << energy.external
              << "): the run is unstable; reduce the Courant factor";
      throw std::runtime_error(message.str());
    }



    void
    CentralDifference::serialize(Archive &archive)
    {
      archive.section("CentralDifference");
      archive &u &v &a &f_int &f_ext &energy &time &step;
      if (archive.loading())
        resumed = true;
    }



    void
    CentralDifference::run(
      const std::function<void(const StepInfo &)> &observer)
    {
      const DistributedVector &mass = system.lumped_mass();
      if (!resumed)
        {
          system.initial_velocity(v);
          system.compute_forces(time, 0, u, v, f_int, f_ext, energy.plastic);
          compute_acceleration();
          // The initial kinetic energy counts as external work put in at
          // t = 0.
          energy.kinetic  = kinetic_energy();
          energy.external = energy.kinetic;
          energy.update_peak();
          observer({step, time, 0, energy, u, v});
        }

      while (time < settings.end_time * (1 - 1e-12))
        {
          double dt = settings.courant_factor * system.stable_time_step();
          if (!(dt > 0) || !std::isfinite(dt))
            throw std::runtime_error(
              "the stable time step is not positive at step " +
              std::to_string(step));
          dt = std::min(dt, settings.end_time - time);

          v.add(0.5 * dt, a);
          du.equ(dt, v);
          u += du;
          f_int_old = f_int;
          f_ext_old = f_ext;
          time += dt;
          ++step;
          system.compute_forces(time, dt, u, v, f_int, f_ext, energy.plastic);
          compute_acceleration();
          v.add(0.5 * dt, a);

          // Trapezoidal works over the increment du and the kinetic energy,
          // in one pass over the local entries and one reduction.
          double local[3] = {0, 0, 0};
          for (unsigned int i = 0; i < v.locally_owned_size(); ++i)
            {
              const double d = du.local_element(i);
              local[0] +=
                d * (f_int.local_element(i) + f_int_old.local_element(i));
              local[1] +=
                d * (f_ext.local_element(i) + f_ext_old.local_element(i));
              local[2] +=
                mass.local_element(i) * v.local_element(i) * v.local_element(i);
            }
          double global[3];
          dealii::Utilities::MPI::sum(dealii::ArrayView<const double>(local, 3),
                                      v.get_mpi_communicator(),
                                      dealii::ArrayView<double>(global, 3));
          energy.internal += 0.5 * global[0];
          energy.external += 0.5 * global[1];
          energy.kinetic = 0.5 * global[2];
          energy.update_peak();

          check_stability();
          observer({step, time, dt, energy, u, v});
        }
    }
  } // namespace TimeIntegration
} // namespace meshfrac
