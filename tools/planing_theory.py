"""Linearised 2-D planing of a flat plate on deep water, or on a supercritical stream of finite depth.

The reference of docs/validation.md "The 2-D planing plate": the classical linear planing theory
(Wagner 1932 for the gliding plate at infinite Froude number; the free-surface kernel of Lamb,
Hydrodynamics 1932, sections 242-246, for a pressure travelling over water of finite depth, in the
pressure-distribution formulation of Maruo 1967 and Doctors 1974), solved here by Glauert's series.

A stream U (along +x) of depth H under gravity g carries a pressure p(x) on its free surface over the
wetted length 0 < x < l (x = 0 the spray root, x = l the trailing edge). Linearised, the surface
elevation is zeta^(k) = p^(k) / (rho (U^2 k coth(kH) - g)); with U^2 > g H (supercritical) the
denominator never vanishes, so the stream carries no waves and the displacement is local; on deep
water (U^2 |k| - g) it vanishes at k = g / U^2, the plate's trailing waves, taken with Rayleigh's
radiation condition (no waves upstream). The plate
at trim tau imposes the slope zeta' = -tau on the wetted length; Kutta's condition p(l) = 0 and a
square-root singularity at the spray root make the solution unique for a given l. In l units, with
F = U / sqrt(g l) and h = H / l, p = rho U^2 tau P(x) and

    -(1/pi) PV int P(s) / (x - s) ds + int P(s) m(x - s) ds = -1,            (0 < x < 1)
    m(x) = -(1/pi) int_0^inf e(k) sin(kx) dk,   e(k) = k / (k coth(kh) - 1/F^2) - 1,

(the first term alone is the infinite-Froude problem of a flat aerofoil, P = sqrt((1 - x) / x),
normal force pi tau (rho U^2 / 2) l, centre of pressure l / 4 behind the spray root). With
x = (1 - cos theta) / 2 and P = A0 cot(theta / 2) + sum A_n sin(n theta) (Glauert), the Cauchy
term is A0 - sum A_n cos(n theta); the A_n come from collocation. The trailing edge then lies
d = -tau l int P(s) kappa(1 - s) ds below the stream's level, kappa(x) = (1/pi) int_0^inf
cos(kx) / (k coth(kh) - 1/F^2) dk; on a supercritical stream d < 0: the water rises to meet the
plate, whose trailing edge lies above the undisturbed level (and that wetted state is unstable: a
plate held there either dries or wets to its leading edge), so the validation runs on deep water
(h None: the kernels in closed form, with the waves the plate trails), where d > 0 for F < 2.

    planing_theory.py            a table for deep water
    planing_theory.py --check    the limits (infinite Froude number, finite depth, low Froude number)
"""
import math

import numpy as np
from scipy import integrate, special

TERMS = 12  # Glauert terms; the normal force changes by < 1e-4 from 8 to 16 terms
QUAD = 400  # Gauss-Legendre points in theta for the regular kernels


def _kernel_tables(F, h, xs):
    """m(x) and kappa(x) on x >= 0 (m is odd, kappa even), each with its slow tail subtracted and
    added back in closed form so the Fourier integrals converge fast."""
    def e(k):
        return k / (k / np.tanh(k * h) - 1 / F**2) - 1 if k > 0 else -1.0

    def f(k):
        return 1 / (k / np.tanh(k * h) - 1 / F**2) if k > 0 else 1 / (1 / h - 1 / F**2)

    m, kap = [], []
    for x in xs:
        if x == 0:
            m.append(0.0)
            kap.append(np.nan)
            continue
        # e(k) ~ 1/(F^2 k): subtract (1/F^2) k / (k^2 + 1), whose sine transform is (pi/2) e^-x
        r, _ = integrate.quad(lambda k: e(k) - k / (F**2 * (k * k + 1)), 0, np.inf, weight="sin", wvar=x, limlst=200)
        m.append(-(r + math.pi / 2 * math.exp(-x) / F**2) / math.pi)
        # f(k) ~ 1/k: subtract 1/sqrt(k^2 + 1), whose cosine transform is K0(x)
        r, _ = integrate.quad(lambda k: f(k) - 1 / math.sqrt(k * k + 1), 0, np.inf, weight="cos", wvar=x, limlst=200)
        kap.append((r + special.k0(x)) / math.pi)
    return np.array(m), np.array(kap)


def _deep_m(F, x):
    """The deep-water slope kernel less the Cauchy part, at any x (vectorised), in closed form
    (a = |x| / F^2): the principal value of its Fourier integral in sine and cosine integrals, plus
    the free wave that cancels the standing wave upstream (Rayleigh's radiation condition: the
    waves trail the plate)."""
    k0 = 1 / F**2
    a = k0 * np.abs(x)
    si, ci = special.sici(np.maximum(a, 1e-300))
    odd = k0 / math.pi * (np.sin(a) * ci - np.cos(a) * (si + math.pi / 2))
    odd = np.where(a > 0, odd, -k0 / 2)
    return np.sign(x) * odd - k0 * np.cos(k0 * x)


def _deep_kappa(F, x):
    """The deep-water elevation kernel (log-singular at 0), at any x (vectorised)."""
    k0 = 1 / F**2
    a = np.maximum(k0 * np.abs(x), 1e-300)
    si, ci = special.sici(a)
    return (-np.cos(a) * ci - np.sin(a) * (si + math.pi / 2)) / math.pi - np.sin(k0 * x)


class PlaningPlate:
    """The linear solution for one wetted length: Froude number F = U / sqrt(g l), depth h = H / l
    (h None: deep water, with the plate's trailing waves)."""

    def __init__(self, F, h=None, terms=TERMS, quad=QUAD):
        if h is not None and F * F <= h:
            raise ValueError("the stream must be supercritical: U^2 > g H (or deep: h None)")
        self.F, self.h = F, h
        t, w = np.polynomial.legendre.leggauss(quad)
        self.theta_q = 0.5 * math.pi * (t + 1)
        self.w_q = 0.5 * math.pi * w
        self.x_q = 0.5 * (1 - np.cos(self.theta_q))
        grid = np.linspace(0, 1, 801)
        self._grid = grid
        if h is not None:
            self._m, self._kappa = _kernel_tables(F, h, grid)
        theta_c = math.pi * (np.arange(terms) + 0.5) / terms  # collocation points
        x_c = 0.5 * (1 - np.cos(theta_c))
        basis_q = self._basis(self.theta_q, terms)  # P's basis at the quadrature points
        jac = 0.5 * np.sin(self.theta_q) * self.w_q  # ds = sin(theta)/2 dtheta
        rows = []
        for xc, tc in zip(x_c, theta_c):
            mq = self.m(xc - self.x_q)
            regular = basis_q @ (mq * jac)
            cauchy = np.array([1.0] + [-math.cos(n * tc) for n in range(1, terms)])
            rows.append(cauchy - regular)
        self.A = np.linalg.solve(np.array(rows), np.ones(terms))
        self._basis_q, self._jac = basis_q, jac

    @staticmethod
    def _basis(theta, terms):
        out = [1 / np.tan(theta / 2)] + [np.sin(n * theta) for n in range(1, terms)]
        return np.array(out)

    def m(self, x):
        if self.h is None:  # deep water: m is not odd (the trailing waves)
            return np.array(_deep_m(self.F, np.asarray(x, dtype=float)))
        return np.sign(x) * np.interp(np.abs(x), self._grid, self._m)

    def kappa(self, x):
        if self.h is None:
            return np.array(_deep_kappa(self.F, np.asarray(x, dtype=float)))
        x = np.maximum(np.abs(x), 1e-300)
        # kappa ~ -(1/pi) ln(x) near 0 (from K0): interpolate kappa + ln(x)/pi, which is smooth
        smooth = self._kappa[1:] + np.log(self._grid[1:]) / math.pi
        return np.interp(np.maximum(x, self._grid[1]), self._grid[1:], smooth) - np.log(x) / math.pi

    def pressure(self, x):
        """P(x) = p / (rho U^2 tau) at x in (0, 1) from the spray root."""
        theta = np.arccos(1 - 2 * np.asarray(x))
        return self.A @ self._basis(theta, len(self.A))

    def normal_force(self):
        """int_0^1 P ds: the normal force over rho U^2 tau l (pi/2 at infinite F)."""
        return 0.5 * math.pi * (self.A[0] + 0.5 * self.A[1])

    def centre_from_trailing_edge(self):
        """Centre of pressure ahead of the trailing edge, in l (0.75 at infinite F)."""
        a0, a1, a2 = self.A[0], self.A[1], self.A[2] if len(self.A) > 2 else 0.0
        moment_le = 0.25 * (a0 * math.pi / 2 + a1 * math.pi / 2 - a2 * math.pi / 4)
        return 1 - moment_le / self.normal_force()

    def draft(self):
        """Trailing-edge depth below the stream's level over tau l."""
        P = self.A @ self._basis_q
        return -float(np.sum(P * self.kappa(1 - self.x_q) * self._jac))


def reference(wetted_length, speed, depth=None, g=9.81):
    """The linear solution for a wetted length l (m) in a stream U of depth H (None: deep water):
    C_N / tau (C_N = N / (rho U^2 l / 2)), the centre of pressure ahead of the trailing edge over l,
    and the trailing edge's depth below the stream's level over tau l."""
    p = PlaningPlate(speed / math.sqrt(g * wetted_length), None if depth is None else depth / wetted_length)
    return {"F": p.F, "h": p.h, "c_n_over_tau": 2 * p.normal_force(),
            "cp_from_trailing_edge": p.centre_from_trailing_edge(), "draft_over_tau_l": p.draft()}


def check():
    """The solution against its closed-form limits (ctest planing_theory_limits); exit 1 on a miss."""
    misses = []

    def expect(what, value, target, tol):
        ok = abs(value - target) <= tol
        print(f"{'ok  ' if ok else 'MISS'} {what}: {value:.5f} (reference {target:.5f}, tolerance {tol:g})")
        if not ok:
            misses.append(what)

    deep = PlaningPlate(F=200.0)
    # Wagner's gliding plate (infinite Froude number and depth): C_N = pi tau, centre at 3/4 l
    expect("C_N / (pi tau), F 200, deep", 2 * deep.normal_force() / math.pi, 1.0, 1e-3)
    expect("centre of pressure / l, F 200, deep", deep.centre_from_trailing_edge(), 0.75, 1e-3)
    # Finite depth at infinite Froude number is half an aerofoil in a closed tunnel 2H high: lift
    # (1 + 2 sigma) times the free-air value, sigma = (pi^2 / 48) (c / 2H)^2 (Allen and Vincenti 1944)
    for h in (2.0, 4.0):
        sigma = math.pi**2 / 48 * (1 / (2 * h)) ** 2
        expect(f"C_N / (pi tau), F 1000, depth {h:g} l", 2 * PlaningPlate(F=1000.0, h=h).normal_force() / math.pi,
               1 + 2 * sigma, 0.1 * sigma)
    # Towards hydrostatics at low Froude number: the spray root at the stream's level (d = tau l)
    expect("trailing-edge depth / (tau l), F 0.3, deep", PlaningPlate(F=0.3).draft(), 1.0, 0.1)
    # Converged in the number of Glauert terms at the validation's Froude number
    expect("C_N / tau, F 1, deep, 12 against 20 terms", 2 * PlaningPlate(F=1.0).normal_force(),
           2 * PlaningPlate(F=1.0, terms=20, quad=800).normal_force(), 1e-3)
    return 1 if misses else 0


if __name__ == "__main__":
    import sys
    if "--check" in sys.argv:
        sys.exit(check())
    for F in (5.0, 2.0, 1.5, 1.25, 1.0, 0.8):
        p = PlaningPlate(F=F)
        print(f"deep, F {F}: C_N / tau {2 * p.normal_force():.4f}, centre {p.centre_from_trailing_edge():.4f} l "
              f"ahead of the trailing edge, trailing edge {p.draft():.4f} tau l below the level")
