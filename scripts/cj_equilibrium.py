#!/usr/bin/python3
"""Equilibrium Chapman-Jouguet detonation of C2H4 + 3 O2 (T1 = 295 K), independent of meshfrac.

The reference the two-gamma gas model of meshfrac (GasParameters, TwoGammaGas) is fitted to.

Model
    Reactants: 1 C2H4 + 3 O2, ideal gas at p1, T1 = 295 K, frozen.
    Products: ideal gas in chemical equilibrium among CO2, CO, H2O, H2, O2, OH, H,
    O, HO2, H2O2 (the C/H/O species of GRI-Mech 3.0 that matter at 3000-4500 K;
    the hydrocarbon species are below 1e-9 in mole fraction there).
    Equilibrium at fixed (T, v): minimum Helmholtz energy under the element
    constraints, by its convex dual in the element potentials lambda
    (n_j = exp(a_j . lambda - g_j/(R T)) p0 v / (R T); Newton on lambda with a
    backtracking line search on the dual function).
    Hugoniot: h2(T2, v2) - h1 = (p2 - p1)(v1 + v2)/2 solved for T2 at each v2.
    CJ point: the minimum of U^2 = v1^2 (p2 - p1)/(v1 - v2) along the equilibrium
    Hugoniot, located as the root of d(U^2)/dv2 and checked against the sonic
    condition with the equilibrium sound speed (printed: w2 / c_eq - 1).
    Plateau of the closed-end Taylor-Zeldovich wave: along the CJ isentrope (with
    shifting equilibrium) u_CJ = int_{v_CJ}^{v3} rho c_eq dv, i.e. the Riemann
    invariant u - int dp/(rho c) carried to u = 0; p3 = p(v3), c3 = c_eq(v3).
    gamma at CJ: the equilibrium isentropic exponent rho c_eq^2 / p (the one for
    which P_CJ (1 + gamma) = p1 + rho1 U_CJ^2 holds); the frozen cp/cv is printed
    for comparison.

Thermodynamic data
    NASA 7-coefficient polynomials of GRI-Mech 3.0 (gri30_thermo.dat, 7/30/99), as
    converted in Cantera's data/gri30.yaml (github.com/Cantera/cantera, file
    data/gri30.yaml at commit 552e9126ae712d8b0460430a234dcc05ecb95963), species
    H2, H, O, O2, OH, H2O, HO2, H2O2, CO, CO2, C2H4; reference pressure 1 bar;
    atomic masses H 1.008, C 12.011, O 15.999 (Cantera's). The high-temperature
    polynomials are fitted up to 3500 K and are extrapolated above it, as Cantera
    (and so the GRI-Mech 3.0 reference rows) does.

Two-gamma fit
    For each p1 the two-gamma model (gamma1 = 1.341, W1 = 31.0 g/mol, as
    GasParameters) reproduces U_CJ, P_CJ and T_CJ exactly with
        gamma2 = (p1 + rho1 U^2) / P_CJ - 1                    (momentum + sonic)
        q      = (K - 1/2) U^2 + 2 K b + K b^2 / U^2 - c1^2/(gamma1 - 1)   (energy)
        W2     = R_u T_CJ rho_CJ / P_CJ,  rho_CJ = rho1 (gamma2 + 1) / (gamma2 (1 + b/U^2))
    with b = p1/rho1, rho1 = p1 W1/(R_u T1), c1^2 = gamma1 b, K = gamma2^2/(2(gamma2^2 - 1))
    (TwoGammaGas::chapman_jouguet() solved backwards). --cxx prints these rows
    for the table in source/loading/gas_parameters.cc.

Usage
    /usr/bin/python3 scripts/cj_equilibrium.py            # check + the table, 80..180 kPa by 10 kPa
    /usr/bin/python3 scripts/cj_equilibrium.py --cxx      # + the rows of the C++ fit table
    /usr/bin/python3 scripts/cj_equilibrium.py --check-fit  # + the interpolated fit every 10 kPa
    /usr/bin/python3 scripts/cj_equilibrium.py --csv FILE # also write the table as CSV
    /usr/bin/python3 scripts/cj_equilibrium.py --p1 50e3 100e3 ...  # other initial pressures
    /usr/bin/python3 scripts/cj_equilibrium.py --T1 300 --cxx      # another initial temperature

It exits non-zero if the 100 and 180 kPa rows differ from the GRI-Mech 3.0
reference rows of doc/theory.md section 7 by more than 0.5% in U_CJ, P_CJ or T_CJ
(or, with --check-fit, if the interpolated fit misses U_CJ or P_CJ by 0.5%).
"""
import argparse
import sys

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.optimize import brentq

RU = 8.314462618  # J/(mol K)
P0 = 1e5  # Pa, reference pressure of the polynomials
T1 = 295.0
ATOMIC_MASS = {"C": 12.011, "H": 1.008, "O": 15.999}  # g/mol
ELEMENTS = ("C", "H", "O")

# name: (composition, low-T coefficients (200-1000 K), high-T coefficients (1000-3500 K))
NASA7 = {
    "H2": ({"H": 2},
           [2.34433112, 7.98052075e-03, -1.9478151e-05, 2.01572094e-08, -7.37611761e-12, -917.935173, 0.683010238],
           [3.3372792, -4.94024731e-05, 4.99456778e-07, -1.79566394e-10, 2.00255376e-14, -950.158922, -3.20502331]),
    "H": ({"H": 1},
          [2.5, 7.05332819e-13, -1.99591964e-15, 2.30081632e-18, -9.27732332e-22, 2.54736599e+04, -0.446682853],
          [2.50000001, -2.30842973e-11, 1.61561948e-14, -4.73515235e-18, 4.98197357e-22, 2.54736599e+04, -0.446682914]),
    "O": ({"O": 1},
          [3.1682671, -3.27931884e-03, 6.64306396e-06, -6.12806624e-09, 2.11265971e-12, 2.91222592e+04, 2.05193346],
          [2.56942078, -8.59741137e-05, 4.19484589e-08, -1.00177799e-11, 1.22833691e-15, 2.92175791e+04, 4.78433864]),
    "O2": ({"O": 2},
           [3.78245636, -2.99673416e-03, 9.84730201e-06, -9.68129509e-09, 3.24372837e-12, -1063.94356, 3.65767573],
           [3.28253784, 1.48308754e-03, -7.57966669e-07, 2.09470555e-10, -2.16717794e-14, -1088.45772, 5.45323129]),
    "OH": ({"O": 1, "H": 1},
           [3.99201543, -2.40131752e-03, 4.61793841e-06, -3.88113333e-09, 1.3641147e-12, 3615.08056, -0.103925458],
           [3.09288767, 5.48429716e-04, 1.26505228e-07, -8.79461556e-11, 1.17412376e-14, 3858.657, 4.4766961]),
    "H2O": ({"H": 2, "O": 1},
            [4.19864056, -2.0364341e-03, 6.52040211e-06, -5.48797062e-09, 1.77197817e-12, -3.02937267e+04, -0.849032208],
            [3.03399249, 2.17691804e-03, -1.64072518e-07, -9.7041987e-11, 1.68200992e-14, -3.00042971e+04, 4.9667701]),
    "HO2": ({"H": 1, "O": 2},
            [4.30179801, -4.74912051e-03, 2.11582891e-05, -2.42763894e-08, 9.29225124e-12, 294.80804, 3.71666245],
            [4.0172109, 2.23982013e-03, -6.3365815e-07, 1.1424637e-10, -1.07908535e-14, 111.856713, 3.78510215]),
    "H2O2": ({"H": 2, "O": 2},
             [4.27611269, -5.42822417e-04, 1.67335701e-05, -2.15770813e-08, 8.62454363e-12, -1.77025821e+04, 3.43505074],
             [4.16500285, 4.90831694e-03, -1.90139225e-06, 3.71185986e-10, -2.87908305e-14, -1.78617877e+04, 2.91615662]),
    "CO": ({"C": 1, "O": 1},
           [3.57953347, -6.1035368e-04, 1.01681433e-06, 9.07005884e-10, -9.04424499e-13, -1.4344086e+04, 3.50840928],
           [2.71518561, 2.06252743e-03, -9.98825771e-07, 2.30053008e-10, -2.03647716e-14, -1.41518724e+04, 7.81868772]),
    "CO2": ({"C": 1, "O": 2},
            [2.35677352, 8.98459677e-03, -7.12356269e-06, 2.45919022e-09, -1.43699548e-13, -4.83719697e+04, 9.90105222],
            [3.85746029, 4.41437026e-03, -2.21481404e-06, 5.23490188e-10, -4.72084164e-14, -4.8759166e+04, 2.27163806]),
    "C2H4": ({"C": 2, "H": 4},
             [3.95920148, -7.57052247e-03, 5.70990292e-05, -6.91588753e-08, 2.69884373e-11, 5089.77593, 4.09733096],
             [2.03611116, 0.0146454151, -6.71077915e-06, 1.47222923e-09, -1.25706061e-13, 4939.88614, 10.3053693]),
}
T_MID = 1000.0

PRODUCTS = ("CO2", "CO", "H2O", "H2", "O2", "OH", "H", "O", "HO2", "H2O2")
REACTANTS = {"C2H4": 1.0, "O2": 3.0}

# Two-gamma model constants of the reactants (GasParameters defaults).
GAMMA1, W1 = 1.341, 0.0310

# GRI-Mech 3.0 equilibrium CJ rows of doc/theory.md section 7:
# p1: U_CJ [m/s], P_CJ [Pa], T_CJ [K], gamma, p3 [Pa], c3/U_CJ
REFERENCE = {100e3: (2374, 3.378e6, 3934, 1.139, 1.247e6, 0.507),
             180e3: (2402, 6.215e6, 4063, 1.142, 2.290e6, 0.507)}


def set_initial_temperature(value):
    global T1
    T1 = value


def molar_mass(species):
    return 1e-3 * sum(ATOMIC_MASS[e] * k for e, k in NASA7[species][0].items())


def coefficients(species, T):
    _, low, high = NASA7[species]
    return np.asarray(low if T < T_MID else high)


def cp_R(species, T):
    a = coefficients(species, T)
    return a[0] + T * (a[1] + T * (a[2] + T * (a[3] + T * a[4])))


def h_RT(species, T):
    a = coefficients(species, T)
    return a[0] + T * (a[1] / 2 + T * (a[2] / 3 + T * (a[3] / 4 + T * a[4] / 5))) + a[5] / T


def s_R(species, T):
    """Standard-state entropy at P0."""
    a = coefficients(species, T)
    return a[0] * np.log(T) + T * (a[1] + T * (a[2] / 2 + T * (a[3] / 3 + T * a[4] / 4))) + a[6]


class Products:
    """The product mixture at fixed element amounts b [mol/kg]."""

    def __init__(self, element_moles):
        self.a = np.array([[NASA7[s][0].get(e, 0) for s in PRODUCTS] for e in ELEMENTS], float)
        self.b = np.asarray(element_moles, float)
        self.W = np.array([molar_mass(s) for s in PRODUCTS])
        self.lam = None

    def equilibrium(self, T, v):
        """Moles n_j [mol/kg] in equilibrium at temperature T [K], specific volume v [m^3/kg]."""
        g = np.array([h_RT(s, T) - s_R(s, T) for s in PRODUCTS])
        scale = np.log(P0 * v / (RU * T))
        base = scale - g  # ln n_j = a_j . lambda + base_j

        def moles(lam):
            return np.exp(np.clip(self.a.T @ lam + base, -700, 700))

        def dual(lam):  # convex; its gradient is the element residual
            return moles(lam).sum() - lam @ self.b

        def newton(lam, iterations):
            for _ in range(iterations):
                n = moles(lam)
                residual = self.a @ n - self.b
                if np.max(np.abs(residual) / self.b) < 1e-13:
                    return lam
                jacobian = (self.a * n) @ self.a.T
                step = np.linalg.solve(jacobian, -residual)
                # Backtracking on the dual function while far from the solution
                # (near it, the full Newton step; the dual's decrease is then
                # below its round-off).
                f0, t = dual(lam), 1.0
                while (np.max(np.abs(residual) / self.b) > 1e-6 and t > 1e-12 and
                       dual(lam + t * step) > f0 + 1e-4 * t * (residual @ step)):
                    t *= 0.5
                lam = lam + t * step
            return None

        # Warm start from the previous solution; if that is too far off, start
        # from a guess of the major species CO, H2O, O2 (independent element vectors).
        lam = None if self.lam is None else newton(self.lam.copy(), 30)
        if lam is None:
            guess = {"CO": 0.5 * self.b[0], "H2O": 0.4 * self.b[1], "O2": 0.1 * self.b[2]}
            idx = [PRODUCTS.index(s) for s in guess]
            lam = newton(np.linalg.solve(self.a[:, idx].T, np.log(list(guess.values())) - base[idx]), 200)
        if lam is None:
            raise RuntimeError(f"equilibrium did not converge at T = {T}, v = {v}")
        self.lam = lam
        return moles(lam)

    def state(self, T, v):
        """p [Pa], h [J/kg], s [J/(kg K)], frozen cp [J/(kg K)], moles of the equilibrium at (T, v)."""
        n = self.equilibrium(T, v)
        N = n.sum()
        p = N * RU * T / v
        h = RU * T * sum(nj * h_RT(s, T) for nj, s in zip(n, PRODUCTS))
        s_mix = RU * sum(nj * (s_R(s, T) - np.log(nj / N * p / P0)) for nj, s in zip(n, PRODUCTS))
        cp = RU * sum(nj * cp_R(s, T) for nj, s in zip(n, PRODUCTS))
        return p, h, s_mix, cp, n

    def temperature_on_isentrope(self, s_target, v, T_guess):
        return brentq(lambda T: self.state(T, v)[2] - s_target, 0.7 * T_guess, 1.3 * T_guess, xtol=1e-10)

    def sound_speed(self, T, v, relative_step=1e-5):
        """Equilibrium sound speed sqrt(-v^2 (dp/dv)_s), by central differences on the isentrope."""
        s = self.state(T, v)[2]
        pressures = []
        for sign in (1, -1):
            vv = v * (1 + sign * relative_step)
            pressures.append(self.state(self.temperature_on_isentrope(s, vv, T), vv)[0])
        dpdv = (pressures[0] - pressures[1]) / (2 * relative_step * v)
        return np.sqrt(-v * v * dpdv)


def reactants(p1):
    """rho1, h1 [J/kg], element moles [mol/kg], W [kg/mol] of C2H4 + 3 O2 at p1, T1."""
    mass = sum(k * molar_mass(s) for s, k in REACTANTS.items())
    h1 = RU * T1 * sum(k * h_RT(s, T1) for s, k in REACTANTS.items()) / mass
    b = [sum(k * NASA7[s][0].get(e, 0) for s, k in REACTANTS.items()) / mass for e in ELEMENTS]
    W = mass / sum(REACTANTS.values())
    return p1 * W / (RU * T1), h1, b, W


def cj_state(p1):
    """The equilibrium CJ state and the closed-end plateau at initial pressure p1 [Pa]."""
    rho1, h1, b, W_1 = reactants(p1)
    v1 = 1 / rho1
    gas = Products(b)

    def hugoniot_temperature(v2):
        def residual(T):
            p2, h2, *_ = gas.state(T, v2)
            return h2 - h1 - 0.5 * (p2 - p1) * (v1 + v2)
        return brentq(residual, 2000, 6000, xtol=1e-11)

    def speed_squared(v2):
        T = hugoniot_temperature(v2)
        p2 = gas.state(T, v2)[0]
        return v1 * v1 * (p2 - p1) / (v1 - v2)

    # d(U^2)/dv2 = 0: a root between density ratios 1.5 and 2.2.
    def slope(v2, dv=1e-6):
        return (speed_squared(v2 * (1 + dv)) - speed_squared(v2 * (1 - dv))) / (2 * dv * v2)

    v2 = brentq(slope, v1 / 2.2, v1 / 1.5, xtol=1e-12 * v1)
    T2 = hugoniot_temperature(v2)
    p2, h2, s2, cp2, n2 = gas.state(T2, v2)
    U = np.sqrt(v1 * v1 * (p2 - p1) / (v1 - v2))
    w2 = U * v2 / v1
    c2 = gas.sound_speed(T2, v2)
    u2 = U - w2
    N2 = n2.sum()
    gamma_frozen = cp2 / (cp2 - N2 * RU)
    gamma_eq = c2 * c2 / (p2 * v2)

    # Taylor-Zeldovich plateau: integrate rho c dv along the CJ isentrope until it equals u_CJ.
    v_grid = v2 * np.exp(np.linspace(0, np.log(3.0), 81))
    T_grid, p_grid, c_grid = [], [], []
    T = T2
    for v in v_grid:
        T = gas.temperature_on_isentrope(s2, v, T)
        T_grid.append(T)
        p_grid.append(gas.state(T, v)[0])
        c_grid.append(gas.sound_speed(T, v))
    x = np.log(v_grid)
    rho_c_v = np.array(c_grid)  # rho c dv = c d(ln v)
    integral = CubicSpline(x, rho_c_v).antiderivative()
    x3 = brentq(lambda xx: integral(xx) - u2, x[0], x[-1], xtol=1e-13)
    p3 = float(np.exp(CubicSpline(x, np.log(p_grid))(x3)))
    c3 = float(CubicSpline(x, c_grid)(x3))
    T3 = float(CubicSpline(x, T_grid)(x3))

    mole_fractions = dict(zip(PRODUCTS, n2 / N2))
    return dict(p1=p1, rho1=rho1, U=U, P=p2, T=T2, rho=1 / v2, u=u2, c=c2, sonic=w2 / c2 - 1,
                gamma=gamma_eq, gamma_frozen=gamma_frozen, W=1 / N2, p3=p3, c3=c3, T3=T3,
                x=mole_fractions)


def two_gamma_fit(row):
    """gamma2, q [J/kg], W2 [kg/mol] of the two-gamma model that reproduces U_CJ, P_CJ, T_CJ."""
    p1, U, P, T = row["p1"], row["U"], row["P"], row["T"]
    rho1 = p1 * W1 / (RU * T1)
    b = p1 / rho1
    gamma2 = (p1 + rho1 * U * U) / P - 1
    K = gamma2 ** 2 / (2 * (gamma2 ** 2 - 1))
    q = (K - 0.5) * U * U + 2 * K * b + K * b * b / (U * U) - GAMMA1 * b / (GAMMA1 - 1)
    rho2 = rho1 * (gamma2 + 1) / (gamma2 * (1 + b / (U * U)))
    W2 = RU * T * rho2 / P
    return gamma2, q, W2


# Initial pressures [Pa] of the rows of the two-gamma fit table in
# source/loading/gas_parameters.cc (80..180 kPa is the validated range).
FIT_PRESSURES = [40e3, 60e3, 80e3, 100e3, 120e3, 140e3, 160e3, 180e3, 200e3, 250e3, 300e3]


def cxx_row(p1, fit):
    """The row as printed for the C++ table (its rounding is part of the fit)."""
    gamma2, q, W2 = fit
    return float(f"{p1:.6g}"), float(f"{gamma2:.6f}"), float(f"{W2:.7f}"), float(f"{q:.6e}")


def interpolated_fit(rows, p1):
    """gamma2, q, W2 linear in ln p1 between the table rows (as GasParameters::equilibrium_fit)."""
    x = np.log([r[0] for r in rows])
    return tuple(float(np.interp(np.log(p1), x, [r[k] for r in rows])) for k in (1, 3, 2))


def two_gamma_cj(p1, gamma2, q, W2):
    """U_CJ, P_CJ, T_CJ, p3 of the two-gamma model (as TwoGammaGas::chapman_jouguet)."""
    rho1 = p1 * W1 / (RU * T1)
    b = p1 / rho1
    K = gamma2 ** 2 / (2 * (gamma2 ** 2 - 1))
    A, B, C = K - 0.5, 2 * K * b - GAMMA1 * b / (GAMMA1 - 1) - q, K * b * b
    U2 = (-B + np.sqrt(B * B - 4 * A * C)) / (2 * A)
    x = gamma2 / (gamma2 + 1) * (1 + b / U2)
    U, P = np.sqrt(U2), rho1 * U2 * x / gamma2
    c2 = U * x
    c3 = (gamma2 + 1) / 2 * c2 - (gamma2 - 1) / 2 * U
    return U, P, P / (rho1 / x * RU / W2), P * (c3 / c2) ** (2 * gamma2 / (gamma2 - 1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--p1", type=float, nargs="+",
                        default=[80e3, 90e3, 100e3, 110e3, 120e3, 130e3, 140e3, 150e3, 160e3, 170e3, 180e3])
    parser.add_argument("--cxx", action="store_true",
                        help="print the C++ rows of the two-gamma fit at FIT_PRESSURES")
    parser.add_argument("--check-fit", action="store_true",
                        help="the interpolated fit against the equilibrium every 10 kPa over 80..180 kPa")
    parser.add_argument("--csv", help="write the table to this CSV file")
    parser.add_argument("--species", action="store_true", help="print the CJ mole fractions")
    parser.add_argument("--T1", type=float, default=T1,
                        help="initial temperature [K] (default 295; the reference rows are for 295 K)")
    args = parser.parse_args()
    set_initial_temperature(args.T1)

    reference = REFERENCE if T1 == 295.0 else {}
    pressures = sorted(set(args.p1) | set(reference))
    rows = {p1: cj_state(p1) for p1 in pressures}

    print(f"Equilibrium CJ detonation of C2H4 + 3 O2, T1 = {T1:g} K (GRI-Mech 3.0 thermodynamics)\n")
    print("| p1 [kPa] | U_CJ [m/s] | P_CJ [MPa] | T_CJ [K] | rho_CJ [kg/m^3] | gamma_eq at CJ | "
          "gamma_frozen | W_CJ [g/mol] | p3 [MPa] | c3/U_CJ | w2/c_eq - 1 |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for p1, r in rows.items():
        print(f"| {p1 / 1e3:.0f} | {r['U']:.1f} | {r['P'] / 1e6:.4f} | {r['T']:.1f} | {r['rho']:.4f} | "
              f"{r['gamma']:.4f} | {r['gamma_frozen']:.4f} | {1e3 * r['W']:.3f} | {r['p3'] / 1e6:.4f} | "
              f"{r['c3'] / r['U']:.4f} | {r['sonic']:.1e} |")

    if args.species:
        print("\nCJ mole fractions")
        for p1, r in rows.items():
            print(f"  {p1 / 1e3:.0f} kPa: " + ", ".join(f"{s} {x:.4f}" for s, x in r["x"].items()))

    ok = True
    if reference:
        print("\nAgainst the GRI-Mech 3.0 reference rows (doc/theory.md section 7):")
    for p1, (U, P, T, gamma, p3, c3) in reference.items():
        r = rows[p1]
        errors = dict(U=r["U"] / U - 1, P=r["P"] / P - 1, T=r["T"] / T - 1)
        ok &= all(abs(e) < 0.005 for e in errors.values())
        print(f"  {p1 / 1e3:.0f} kPa: U_CJ {100 * errors['U']:+.2f}%, P_CJ {100 * errors['P']:+.2f}%, "
              f"T_CJ {100 * errors['T']:+.2f}%, gamma {r['gamma'] - gamma:+.4f}, "
              f"p3 {100 * (r['p3'] / p3 - 1):+.2f}%, c3/U_CJ {100 * (r['c3'] / r['U'] / c3 - 1):+.2f}%")

    fits = {p1: two_gamma_fit(r) for p1, r in rows.items()}
    print("\nTwo-gamma fit (gamma1 = 1.341, W1 = 31.0 g/mol) reproducing U_CJ, P_CJ, T_CJ:")
    print("| p1 [kPa] | Product gamma | Heat release [J/kg] | Product molar mass [kg/mol] |")
    print("|---|---|---|---|")
    for p1, (gamma2, q, W2) in fits.items():
        print(f"| {p1 / 1e3:.0f} | {gamma2:.5f} | {q:.5e} | {W2:.6f} |")
    if args.cxx or args.check_fit:
        table = [cxx_row(p1, two_gamma_fit(rows[p1] if p1 in rows else cj_state(p1)))
                 for p1 in FIT_PRESSURES]
    if args.cxx:
        print("\nC++ rows {p1 [Pa], gamma2, W2 [kg/mol], q [J/kg]}:")
        for row in table:
            print(f"  {{{row[0]:.6g}, {row[1]:.6f}, {row[2]:.7f}, {row[3]:.6e}}},")
    if args.check_fit:
        print("\nTwo-gamma model with the constants interpolated in ln p1 between the C++ rows,")
        print("against the equilibrium (error = model / equilibrium - 1):")
        print("| p1 [kPa] | U_CJ | P_CJ | T_CJ | p3 |")
        print("|---|---|---|---|---|")
        worst = 0
        for p1 in np.arange(80e3, 180e3 + 1, 10e3):
            r = rows[p1] if p1 in rows else cj_state(p1)
            U, P, T, p3 = two_gamma_cj(p1, *interpolated_fit(table, p1))
            errors = [U / r["U"] - 1, P / r["P"] - 1, T / r["T"] - 1, p3 / r["p3"] - 1]
            worst = max(worst, abs(errors[0]), abs(errors[1]))
            print(f"| {p1 / 1e3:.0f} | " + " | ".join(f"{100 * e:+.4f}%" for e in errors) + " |")
        print(f"largest U_CJ or P_CJ error: {100 * worst:.4f}%")
        ok &= worst < 0.005

    if args.csv:
        with open(args.csv, "w") as f:
            f.write("p1_Pa,U_CJ_m_s,P_CJ_Pa,T_CJ_K,rho_CJ_kg_m3,gamma_eq,gamma_frozen,W_CJ_kg_mol,"
                    "p3_Pa,c3_over_U,product_gamma,heat_release_J_kg,product_molar_mass_kg_mol\n")
            for p1, r in rows.items():
                gamma2, q, W2 = fits[p1]
                f.write(f"{p1:.6g},{r['U']:.3f},{r['P']:.1f},{r['T']:.2f},{r['rho']:.5f},"
                        f"{r['gamma']:.5f},{r['gamma_frozen']:.5f},{r['W']:.6f},{r['p3']:.1f},"
                        f"{r['c3'] / r['U']:.5f},{gamma2:.6f},{q:.6e},{W2:.7f}\n")
    if not ok:
        print("error: the 100 or 180 kPa row differs from the reference by more than 0.5%")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
