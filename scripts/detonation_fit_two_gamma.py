#!/usr/bin/python3
"""The previous single fit of the two-gamma constants of C2H4 + 3 O2.

Superseded as the GasParameters default by the fit per initial pressure
(GasParameters::equilibrium_fit(), made with scripts/cj_equilibrium.py); these
constants are still available as numbers (Product gamma = 1.1396, Product molar
mass = 0.02278, Heat release = 9.582e6, doc/detonation.md).

gamma1 = 1.341 and W1 = 31.0 g/mol are the reactant values of
doc/verification.md section 6.1.
With constant gammas the model's U_CJ and P_CJ / p1 do not depend on p1, so no
choice matches both table rows exactly: gamma2 and q are solved for so that
U_CJ and P_CJ / p1 are the geometric means of the equilibrium values at 100 and
180 kPa (this halves the relative error at both); W2 enters only T_CJ and makes
it the geometric mean of the two equilibrium temperatures. Prints the fitted
constants and the errors against every column of the table of
doc/verification.md section 6.1 (doc/theory.md section 7).

    /usr/bin/python3 scripts/detonation_fit_two_gamma.py
"""
import numpy as np
from scipy.optimize import fsolve

RU = 8.314462618
GAMMA1, W1, T1 = 1.341, 0.0310, 295.0
# p1: U_CJ [m/s], P_CJ [Pa], T_CJ [K], p3 [Pa], c3/U_CJ
# (doc/verification.md section 6.1)
TABLE = {100e3: (2374, 3.378e6, 3934, 1.247e6, 0.507),
         180e3: (2402, 6.215e6, 4063, 2.290e6, 0.507)}


def cj_state(p1, gamma2, w2, q):
    """U_CJ, P_CJ, T_CJ, p3, c3 of the two-gamma model (as TwoGammaGas::chapman_jouguet)."""
    rho1 = p1 / (RU / W1 * T1)
    b = p1 / rho1
    k = gamma2**2 / (2 * (gamma2**2 - 1))
    a_, b_, c_ = k - 0.5, 2 * k * b - GAMMA1 * b / (GAMMA1 - 1) - q, k * b * b
    u2 = (-b_ + np.sqrt(max(b_ * b_ - 4 * a_ * c_, 0))) / (2 * a_)
    x = gamma2 / (gamma2 + 1) * (1 + b / u2)
    u, p2, rho2 = np.sqrt(u2), rho1 * u2 * x / gamma2, rho1 / x
    c2 = u * x
    c3 = (gamma2 + 1) / 2 * c2 - (gamma2 - 1) / 2 * u
    return u, p2, p2 / (rho2 * RU / w2), p2 * (c3 / c2)**(2 * gamma2 / (gamma2 - 1)), c3


def main():
    mean = lambda f: np.sqrt(np.prod([f(p1, row) for p1, row in TABLE.items()]))
    u_target = mean(lambda p1, r: r[0])
    ratio_target = mean(lambda p1, r: r[1] / p1)
    t_target = mean(lambda p1, r: r[2])

    def residual(z):
        u, p2, *_ = cj_state(100e3, z[0], 0.0227, z[1] * 1e6)
        return [u / u_target - 1, p2 / 100e3 / ratio_target - 1]

    gamma2, q = fsolve(residual, [1.14, 9.5])
    w2 = 0.0227 * t_target / cj_state(100e3, gamma2, 0.0227, q * 1e6)[2]
    print(f"fitted: Product gamma = {gamma2:.4f}, Heat release = {q:.3f}e6 J/kg, "
          f"Product molar mass = {w2:.5f} kg/mol")
    # The defaults are these values rounded; their errors:
    gamma2, q, w2 = round(gamma2, 4), round(q, 3) * 1e6, round(w2, 5)
    print(f"errors of the rounded defaults ({gamma2}, {q:.4g}, {w2}):")
    for p1, (u_ref, p_ref, t_ref, p3_ref, c3_ref) in TABLE.items():
        u, p2, t2, p3, c3 = cj_state(p1, gamma2, w2, q)
        print(f"  p1 = {p1 / 1e3:.0f} kPa: U_CJ {100 * (u / u_ref - 1):+.2f}%, "
              f"P_CJ {100 * (p2 / p_ref - 1):+.2f}%, T_CJ {100 * (t2 / t_ref - 1):+.2f}%, "
              f"p3/P_CJ {100 * ((p3 / p2) / (p3_ref / p_ref) - 1):+.2f}%, "
              f"c3/U_CJ {100 * ((c3 / u) / c3_ref - 1):+.2f}%")


if __name__ == "__main__":
    main()
