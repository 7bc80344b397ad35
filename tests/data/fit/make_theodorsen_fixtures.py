#!/usr/bin/env python3
"""Writes the two small Theodorsen run fixtures used by tests/fit (not solver runs).

  theodorsen_pitch_k0.1/  2-D flat plate pitching about c/4, alpha = 5 + 5 sin(w t) deg, k = 0.1
  theodorsen_heave_k0.5/  2-D flat plate heaving, Z (up) = 0.05 sin(w t) m (h0/b = 0.1), k = 0.5

Each has a history.csv in upanel's 2-D column layout and a case.yaml that upanel's case loader
accepts (upanel fit reads it with LoadCase): the NACA 0012 section stands in for the flat plate
(the fits never use the contour), and simulation.steps/time_step match the history's rows.
The coefficients are Theodorsen's closed-form harmonic response (NACA Rep. 496), with C(k) taken
from theodorsen_function_and_heave_lift.csv (same folder), so the fixture has no start-up
transient. V = 1 m/s, c = 1 m. Run from this folder:  python3 make_theodorsen_fixtures.py
"""
import cmath
import csv
import math
import os

V, C = 1.0, 1.0
HERE = os.path.dirname(os.path.abspath(__file__))


def theodorsen_c(k):
    with open(os.path.join(HERE, "theodorsen_function_and_heave_lift.csv")) as f:
        rows = [r for r in csv.DictReader(l for l in f if not l.startswith("#"))]
    for r in rows:
        if abs(float(r["k"]) - k) < 1e-12:
            return complex(float(r["F"]), float(r["G"]))
    raise SystemExit(f"k = {k} not tabulated")


def write_history(folder, comments, rows):
    os.makedirs(os.path.join(HERE, folder), exist_ok=True)
    with open(os.path.join(HERE, folder, "history.csv"), "w") as f:
        for c in comments:
            f.write("# " + c + "\n")
        f.write("step,time_s,Vt_over_c,alpha_deg,heave_m,CL,CD,Cm,bound_circulation,wake_circulation\n")
        for r in rows:
            f.write(",".join("%d" % r[0] if i == 0 else "%.9g" % v for i, v in enumerate(r)) + "\n")


def write_case(folder, text):
    with open(os.path.join(HERE, folder, "case.yaml"), "w") as f:
        f.write(text)


def pitch(k=0.1, mean_deg=5.0, amp_deg=5.0, cycles=4, per_cycle=40):
    ck = theodorsen_c(k)
    lift = 2 * math.pi * ck * (1 + 1j * k) + 1j * math.pi * k - math.pi * k * k / 2  # CL / alpha_hat
    moment = 3 * math.pi / 16 * k * k - 1j * math.pi / 2 * k                         # Cm_c/4 / alpha_hat
    w = 2 * k * V / C
    a0, a1 = math.radians(mean_deg), math.radians(amp_deg)
    dt = 2 * math.pi / w / per_cycle
    rows = []
    for n in range(cycles * per_cycle + 1):
        t = n * dt
        s, c = math.sin(w * t), math.cos(w * t)
        cl = 2 * math.pi * a0 + a1 * (lift.real * s + lift.imag * c)
        cm = a1 * (moment.real * s + moment.imag * c)
        rows.append((n, t, V * t / C, math.degrees(a0 + a1 * s), 0.0, cl, 0.0, cm, 0.0, 0.0))
    write_history("theodorsen_pitch_k0.1", [
        "FIXTURE, not a solver run: Theodorsen (NACA Rep. 496) 2-D flat plate pitching about c/4,",
        f"alpha = {mean_deg:g} + {amp_deg:g} sin(w t) deg, k = w c/(2V) = {k:g}, V = {V:g} m/s, c = {C:g} m;",
        "CL = 2 pi alpha0 + alpha1 Im[(2 pi C(k)(1 + i k) + i pi k - pi k^2/2) e^(i w t)],",
        "Cm(c/4) = alpha1 Im[((3 pi/16) k^2 - i (pi/2) k) e^(i w t)]  (damping -pi/2 per rad),",
        f"C(k) = {ck.real:.6f} {ck.imag:+.6f} i from theodorsen_function_and_heave_lift.csv. CD, circulations: 0 (not modelled).",
        "Written by tests/data/fit/make_theodorsen_fixtures.py."], rows)
    write_case("theodorsen_pitch_k0.1", f"""# FIXTURE for tests/fit (see history.csv): the case a 2-D pitch run would resolve to.
name: theodorsen_pitch_k0_1
mode: 2d
geometry:
  airfoil: naca0012
  chord: {C:g}
motion:
  speed: {V:g}
  alpha_deg: 0
  pitch:
    mean_deg: {mean_deg:g}
    amplitude_deg: {amp_deg:g}
    reduced_frequency: {k:g}
    phase_deg: 0
    pivot_x: 0.25
reference:
  point_x: 0.25
simulation:
  steps: {cycles * per_cycle}
  time_step: {dt!r}
""")


def heave(k=0.5, h0=0.05, cycles=4, per_cycle=40):
    ck = theodorsen_c(k)
    b = C / 2
    q = math.pi * (-k * k - 2 * k * ck.imag + 2j * k * ck.real)  # CL / (h0/b) for h DOWN = h0 e^(iwt)
    w = 2 * k * V / C
    dt = 2 * math.pi / w / per_cycle
    rows = []
    for n in range(cycles * per_cycle + 1):
        t = n * dt
        z_up = h0 * math.sin(w * t)
        # h_down = -z_up = h0 sin(w t + pi): CL = (h0/b) Im[q e^(i (w t + pi))]
        cl = (h0 / b) * (q * cmath.exp(1j * (w * t + math.pi))).imag
        rows.append((n, t, V * t / C, 0.0, z_up, cl, 0.0, 0.0, 0.0, 0.0))
    write_history("theodorsen_heave_k0.5", [
        "FIXTURE, not a solver run: Theodorsen 2-D flat plate in pure heave (plunge),",
        f"heave_m = Z (UP) = {h0:g} sin(w t) m, h0/b = {h0 / b:g}, k = {k:g}, V = {V:g} m/s, c = {C:g} m;",
        "with h = -Z (down): CL = (h0/b) pi [-k^2 - 2 k G + 2 i k F] e^(i w t) (Theodorsen),",
        f"|CL|/(h0/b) = {abs(q):.6f}, phase vs downward h = {math.degrees(cmath.phase(q)):.3f} deg.",
        "Written by tests/data/fit/make_theodorsen_fixtures.py."], rows)
    write_case("theodorsen_heave_k0.5", f"""# FIXTURE for tests/fit (see history.csv): the case a 2-D heave run would resolve to.
name: theodorsen_heave_k0_5
mode: 2d
geometry:
  airfoil: naca0012
  chord: {C:g}
motion:
  speed: {V:g}
  alpha_deg: 0
  heave:
    amplitude: {h0:g}
    reduced_frequency: {k:g}
    phase_deg: 0
reference:
  point_x: 0.25
simulation:
  steps: {cycles * per_cycle}
  time_step: {dt!r}
""")


if __name__ == "__main__":
    pitch()
    heave()
