#!/usr/bin/python3
"""An independent implementation of the Savitsky (1964) long form and whisker spray,
written separately from src/froude/towtank/savitsky.cpp (bisection on every equation, Python
floats), used to produce tests/data/savitsky/gpph-long-form.csv, the cross-check of the C++ code.

Usage: /usr/bin/python3 tools/savitsky_reference.py > tests/data/savitsky/gpph-long-form.csv
"""
import math


def bisect(f, lo, hi, it=300):
    flo = f(lo)
    for _ in range(it):
        mid = 0.5 * (lo + hi)
        fm = f(mid)
        if (fm > 0) == (flo > 0):
            lo, flo = mid, fm
        else:
            hi = mid
    return 0.5 * (lo + hi)


def long_form(V, b, m, lcg, vcg, beta, eps=0.0, f=0.0, rho=1000.0, nu=1e-6, g=9.81):
    D = m * g
    Cv = V / math.sqrt(g * b)
    CLb = D / (0.5 * rho * V * V * b * b)
    CL0 = bisect(lambda c: c - 0.0065 * beta * c ** 0.6 - CLb, 1e-9, 10.0)
    br, er = math.radians(beta), math.radians(eps)

    def state(td):
        t = math.radians(td)
        lam = bisect(lambda l: td ** 1.1 * (0.012 * l ** 0.5 + 0.0055 * l ** 2.5 / Cv ** 2) - CL0, 1e-6, 100.0)
        lp = lam * b * (0.75 - 1 / (5.21 * Cv ** 2 / lam ** 2 + 2.39))
        k = 0.012 * lam ** 0.5 * td ** 1.1
        Vm = V * math.sqrt(1 - (k - 0.0065 * beta * k ** 0.6) / (lam * math.cos(t)))
        Re = Vm * lam * b / nu
        Cf = 0.075 / (math.log10(Re) - 2) ** 2 + 0.0004
        Df = rho * Vm ** 2 * lam * b * b * Cf / (2 * math.cos(br))
        c = lcg - lp
        a = vcg - b / 4 * math.tan(br)
        M = D * ((1 - math.sin(t) * math.sin(t + er)) * c / math.cos(t) - f * math.sin(t)) + Df * (a - f)
        return M, lam, Df, D * math.tan(t) + Df / math.cos(t)

    lo = 0.1
    while (state(lo)[0] > 0) == (state(lo + 0.1)[0] > 0):
        lo += 0.1
    td = bisect(lambda x: state(x)[0], lo, lo + 0.1)
    _, lam, Df, R = state(td)
    t = math.radians(td)
    al = math.atan(math.pi * math.tan(t) / (2 * math.tan(br)))
    th = 2 * al / math.cos(br)
    dl = math.cos(th) / (4 * math.sin(2 * al) * math.cos(br))
    lws = b / (4 * math.sin(2 * al) * math.cos(br))
    Re = V * lws / nu
    Cf = 1.328 * Re ** -0.5 if Re < 1.5e6 else 0.074 * Re ** -0.2 - 4800 / Re
    Rs = 0.5 * rho * V * V * dl * b * b * Cf
    return td, lam, R, Rs


if __name__ == "__main__":
    print("# Savitsky long form for the Generic Prismatic Planing Hull: beam 0.6274 m, 101.51 kg,")
    print("# LCG 0.8439 m, VCG 0.1379 m, deadrise 17.2 deg, rho 1000, nu 1e-6, g 9.81; by tools/savitsky_reference.py")
    print("speed_mps,trim_deg,lambda,resistance_N,spray_resistance_N")
    for V in (5.56, 6.67, 7.78, 8.89, 10.01, 11.12, 12.24):
        td, lam, R, Rs = long_form(V, 0.6274, 101.51, 0.8439, 0.1379, 17.2)
        print("%.2f,%.10g,%.10g,%.10g,%.10g" % (V, td, lam, R, Rs))
