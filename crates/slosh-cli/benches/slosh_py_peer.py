"""Times Slosh-PY (the Python port of SLOSH-ML) on the tanks of `shape_process`, as the peer of `slosh shape`.

It fetches nothing: give it a checkout of https://github.com/chairmanmao256/Slosh-PY (docs/performance.md says
which commit) and a Python with NumPy and SciPy, for example

    python3 -m venv /tmp/slosh-py-venv && /tmp/slosh-py-venv/bin/pip install numpy scipy
    /tmp/slosh-py-venv/bin/python crates/slosh-cli/benches/slosh_py_peer.py --slosh-py /path/to/Slosh-PY

Slosh-PY's `Slosh.py` imports pandas, matplotlib and IPython for its tables and plots only; they are replaced by
empty modules here when they are not installed, so that the timing is of the solve (`Tank(...)` and
`calculate()`: geometry, the Rayleigh-Ritz matrices by 2-D Simpson quadrature, the eigenproblem and the derived
pendulum parameters), at the settings it ships with (N = 10 basis functions, M = 5 of them polynomial, 200
Simpson steps). Its fill ratio is by height, so the sweep uses the same heights as `slosh shape --sweep`.

The sweep solves `--sample` of the fills (10 by default: one fill takes seconds) and scales the time to all of
them. Printed per tank: seconds per fill, wall and CPU (best of the repeats) and, for the first mode, lambda_1 = omega_1^2 a / g with
a the free-surface radius, and m_1 / m, to compare with slosh's values at the same fill.
"""

import argparse
import math
import os
import sys
import tempfile
import time
import types


def stub_modules():
    """Empty stand-ins for the plotting and table modules Slosh.py imports but the solve does not use."""
    for name in ["pandas", "matplotlib", "matplotlib.pyplot", "IPython", "IPython.display", "tqdm"]:
        try:
            __import__(name)
        except ImportError:
            module = types.ModuleType(name)
            module.display = lambda *a, **k: None
            module.tqdm = lambda x, *a, **k: x
            sys.modules[name] = module


def write_contour(path, radius_of_z, height, points):
    """Slosh-PY's contour file: z_ic r_ic z_oc r_oc, the inner contour on the axis (no inner wall)."""
    with open(path, "w") as f:
        f.write(f"0 0 0 0\n{height!r} 0 {0.0!r} {radius_of_z(0.0)!r}\n")
        for k in range(1, points + 1):
            z = height * k / points
            f.write(f"nan nan {z!r} {radius_of_z(z)!r}\n")


def sphere(diameter):
    r = diameter / 2
    return (lambda z: math.sqrt(max(z * (diameter - z), 0.0))), diameter


def capsule(diameter, length):
    a = diameter / 2

    def radius(z):
        if z < a:
            return math.sqrt(max(a * a - (a - z) ** 2, 0.0))
        if z > a + length:
            return math.sqrt(max(a * a - (z - a - length) ** 2, 0.0))
        return a

    return radius, diameter + length


def solve(slosh, contour, settings, lfr):
    tank = slosh.Tank(lfr, fname=contour, settings=settings, delimiter=" ")
    tank.calculate()
    return tank


def first_mode(tank, g, rho):
    omega = tank.omega_k[0]
    a = tank.a
    m = tank.fluid_volume * rho
    return omega * omega * a / g, tank.M_k[1] / m


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--slosh-py", required=True, help="a checkout of Slosh-PY")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--contour-points", type=int, default=2000)
    parser.add_argument("--sweep", type=int, default=100)
    parser.add_argument(
        "--sample", type=int, default=10, help="solve this many of the sweep's fills, evenly spread (all: --sweep)"
    )
    parser.add_argument("--no-sweep", action="store_true")
    args = parser.parse_args()
    stub_modules()
    sys.path.insert(0, os.path.abspath(args.slosh_py))
    import Slosh as slosh  # noqa: E402

    g, rho = 9.80665, 1000.0
    work = tempfile.mkdtemp(prefix="slosh-py-peer-")
    settings = os.path.join(work, "settings.txt")
    with open(settings, "w") as f:
        f.write(f"N: 10\nM: 5\nnsteps: 200\nnmodes: 3\nSpringModeSpinner: 3\ng: {g:.5f}\nrho: {rho:.2f}\n")

    radius, height = sphere(1.0)
    path = os.path.join(work, "sphere.txt")
    write_contour(path, radius, height, args.contour_points)
    best, best_cpu = math.inf, math.inf
    for _ in range(args.repeats):
        start_cpu, start = time.process_time(), time.perf_counter()
        tank = solve(slosh, path, settings, 0.5)
        best = min(best, time.perf_counter() - start)
        best_cpu = min(best_cpu, time.process_time() - start_cpu)
    lam, mass = first_mode(tank, g, rho)
    print(
        f"sphere 1 m, half full: {best:.2f} s wall, {best_cpu:.2f} s CPU per fill; "
        f"lambda_1 {lam:.6f}, m_1/m {mass:.6f}"
    )

    if args.no_sweep:
        return
    radius, height = capsule(51 * 0.0254, 1.0)
    path = os.path.join(work, "capsule.txt")
    write_contour(path, radius, height, args.contour_points)
    n = args.sweep
    sample = max(1, min(args.sample, n))
    picked = sorted({round(i * (n - 1) / max(sample - 1, 1)) for i in range(sample)})
    fills = [0.02 + 0.96 * k / (n - 1) for k in picked]
    start_cpu, start = time.process_time(), time.perf_counter()
    rows = [first_mode(solve(slosh, path, settings, f), g, rho) for f in fills]
    wall, cpu = time.perf_counter() - start, time.process_time() - start_cpu
    per = wall / len(fills)
    print(
        f"capsule 51 in x 1 m, {len(fills)} of the {n} fills: {wall:.2f} s wall, {cpu:.2f} s CPU, "
        f"{per:.2f} s per fill, so {per * n:.0f} s for all {n}"
    )
    for f, (lam, mass) in zip(fills, rows):
        print(f"  fill_height_fraction {f:.4f}: lambda_1 {lam:.6f}, m_1/m {mass:.6f}")


if __name__ == "__main__":
    main()
