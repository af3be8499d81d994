#ifndef meshfrac_loading_two_gamma_gas_h
#define meshfrac_loading_two_gamma_gas_h

#include <cmath>
#include <meshfrac/loading/gas_parameters.h>

namespace meshfrac
{
  namespace Loading
  {
    /**
     * The Chapman-Jouguet state of the two-gamma model and the closed-end
     * plateau of the Taylor-Zeldovich expansion behind it.
     */
    struct CJState
    {
      /// U_CJ [m/s].
      double detonation_speed;
      /// P_CJ [Pa].
      double pressure;
      /// T_CJ [K].
      double temperature;
      /// rho_CJ [kg/m^3].
      double density;
      /// Particle velocity behind the front in the tube frame [m/s].
      double particle_velocity;
      /// Sound speed c_CJ of the products [m/s].
      double sound_speed;
      /// gamma2 of the products.
      double gamma;
      /// p3: pressure of the plateau at the closed end [Pa].
      double plateau_pressure;
      /// c3: sound speed of the plateau [m/s].
      double plateau_sound_speed;
      /// p1 [Pa].
      double initial_pressure;
      /// rho1 [kg/m^3].
      double initial_density;
    };



    /**
     * Perfect-gas mixture of reactants (mass fraction Y) and products
     * (1 - Y), each with constant specific heats:
     *
     *   R(Y)  = Y R1 + (1 - Y) R2,   cv(Y) = Y cv1 + (1 - Y) cv2,
     *   e     = cv(Y) T + Y q,       p = rho R(Y) T = (gamma(Y) - 1) rho (e - Y
     * q)
     *
     * with gamma(Y) - 1 = R(Y) / cv(Y). This is the paper's equation of
     * state p = (gamma - 1)(rho e - rho Y q) with a mixture gamma; for
     * gamma1 = gamma2 it is the paper's form exactly. e is the specific
     * internal energy including the chemical energy Y q.
     */
    class TwoGammaGas
    {
    public:
      /// The universal gas constant [J/(mol K)].
      static constexpr double universal_gas_constant = 8.314462618;

      /// The gas of @p parameters; gamma2, W2 and q are
      /// parameters.product_constants() (the equilibrium fit at p1 unless
      /// set; throws an InputError if the fit does not cover p1).
      explicit TwoGammaGas(const GasParameters &parameters);

      /// Specific gas constant R(Y) [J/(kg K)].
      double
      gas_constant(double Y) const;

      /// Specific heat at constant volume cv(Y) [J/(kg K)].
      double
      cv(double Y) const;

      /// gamma(Y) = 1 + R(Y) / cv(Y).
      double
      gamma(double Y) const;

      /// q [J/kg].
      double
      heat_release() const;

      /// Pressure from the density and the specific internal energy e
      /// (including Y q).
      double
      pressure(double rho, double e, double Y) const;

      /// Specific internal energy e (including Y q) from rho and p.
      double
      internal_energy(double rho, double p, double Y) const;

      /// Temperature p / (rho R(Y)).
      double
      temperature(double rho, double p, double Y) const;

      /// Frozen sound speed sqrt(gamma(Y) p / rho).
      double
      sound_speed(double rho, double p, double Y) const;

      /// The unburnt initial state: rho1 = p1 / (R1 T1).
      double
      initial_density() const;

      /// The initial state's parameters.
      const GasParameters &
      parameters() const;

      /// gamma2, W2 and q in use.
      const ProductConstants &
      product_constants() const;

      /**
       * The CJ state of a detonation in the initial mixture. With
       * w2 = x U the product velocity relative to the front and
       * x = rho1 / rho2, mass, momentum and energy conservation plus the
       * sonic condition w2 = c2 give x = gamma2/(gamma2+1) (1 + b/U^2),
       * b = p1/rho1, and for U^2 the quadratic
       *
       *   (K - 1/2) U^4 + (2 K b - c1^2/(gamma1-1) - q) U^2 + K b^2 = 0,
       *   K = gamma2^2 / (2 (gamma2^2 - 1)),
       *
       * whose larger root is the detonation. With the default
       * (equilibrium-fit) gamma2 and q, U_CJ and P_CJ are the equilibrium
       * values at p1 (GasParameters::equilibrium_fit()). The plateau follows
       * from Taylor-Zeldovich (doc/theory.md section 5.3): c3 = (gamma+1)/2 c_CJ -
       * (gamma-1)/2 U_CJ and p3 = P_CJ (c3/c_CJ)^(2 gamma/(gamma-1)).
       */
      CJState
      chapman_jouguet() const;

    private:
      GasParameters    gas;
      ProductConstants products;
      double           R1, R2, cv1, cv2;
    };

    // ---------------------------- inline functions (the solver's inner loop)

    inline double
    TwoGammaGas::gas_constant(const double Y) const
    {
      return Y * R1 + (1 - Y) * R2;
    }



    inline double
    TwoGammaGas::cv(const double Y) const
    {
      return Y * cv1 + (1 - Y) * cv2;
    }



    inline double
    TwoGammaGas::gamma(const double Y) const
    {
      return 1 + gas_constant(Y) / cv(Y);
    }



    inline double
    TwoGammaGas::heat_release() const
    {
      return products.heat_release;
    }



    inline double
    TwoGammaGas::pressure(const double rho,
                          const double e,
                          const double Y) const
    {
      return rho * gas_constant(Y) / cv(Y) * (e - Y * products.heat_release);
    }



    inline double
    TwoGammaGas::internal_energy(const double rho,
                                 const double p,
                                 const double Y) const
    {
      return cv(Y) * p / (rho * gas_constant(Y)) + Y * products.heat_release;
    }



    inline double
    TwoGammaGas::temperature(const double rho,
                             const double p,
                             const double Y) const
    {
      return p / (rho * gas_constant(Y));
    }



    inline double
    TwoGammaGas::sound_speed(const double rho,
                             const double p,
                             const double Y) const
    {
      return std::sqrt(gamma(Y) * p / rho);
    }
  } // namespace Loading
} // namespace meshfrac

#endif
