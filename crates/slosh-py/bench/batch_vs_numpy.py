#!/usr/bin/env python3
"""slosh.cylinder_batch against NumPy doing the same formulas on the same states, timed in the same run.

NumPy evaluates TM 33-306 Eqs. (11), (22)-(26) for N modes: omega_n = sqrt(g lambda_n tanh(lambda_n h)),
m_n = m 2 tanh(x_n) / (x_n (xi_n^2 - 1)), d_n = -(2 / lambda_n) tanh(x_n / 2), the fixed mass m_0 = m (1 - sum A_n)
and its height (Eq. 26 with Eq. A-137/A-138). It leaves out the fixed-mass inertia I_0 that the library also
computes (a series of its own), so NumPy is given the lighter job. The roots xi_n come from the library.

Prints per-state times (best of --repeat) and the ratio. Usage: batch_vs_numpy.py [--states N] [--modes N]
"""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

import slosh


def numpy_cylinder(radius, depth, accel, density, xi):
    """The same outputs as slosh.cylinder_batch (less I_0), vectorised over states, one mode at a time."""
    mass = density * np.pi * radius * radius * depth
    sum_a = np.zeros_like(radius)
    sum_b = np.zeros_like(radius)
    omega, masses, heights = [], [], []
    for x_n in xi:
        lam = x_n / radius
        x = lam * depth
        tanh = np.tanh(x)
        a_n = 2.0 * tanh / (x * (x_n * x_n - 1.0))
        b_n = 2.0 * (2.0 / np.cosh(x) - 1.0) / (x_n * x_n - 1.0) / (lam * lam * depth)
        omega.append(np.sqrt(accel * lam * tanh))
        masses.append(mass * a_n)
        heights.append(-2.0 / lam * np.tanh(0.5 * x))
        sum_a += a_n
        sum_b += b_n
    fixed = 1.0 - sum_a
    b = 0.25 * radius * radius / depth - 0.5 * depth
    # (states, N) views of (N, states) arrays, as slosh.cylinder_batch returns them
    return {"omega_rad_s": np.stack(omega).T, "mass_kg": np.stack(masses).T,
            "height_m": np.stack(heights).T, "fixed_mass_kg": mass * fixed,
            "fixed_height_m": (b - sum_b) / fixed}


def best(f, repeat):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - start)
    return min(times), out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--states", type=int, default=1_000_000)
    parser.add_argument("--modes", type=int, default=3)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument(
        "--rust-bench-states",
        action="store_true",
        help="the fixed-seed states of crates/slosh/benches/cylinder_batch.rs (to set the Python call beside the Rust one)",
    )
    args = parser.parse_args()
    n = args.states
    if args.rust_bench_states:
        sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "slosh" / "benches"))
        from numpy_cylinder_batch import states

        radius, depth, accel, density = states(n)
    else:
        rng = np.random.default_rng(1966)
        radius = rng.uniform(0.3, 2.0, n)
        depth = radius * rng.uniform(0.05, 3.0, n)  # h/a from shallow to deep
        accel = rng.uniform(0.05, 10.0, n)
        density = rng.uniform(700.0, 1500.0, n)
    xi = [m.xi for m in slosh.cylinder_model(1.0, 1.0, 1.0, 1.0, args.modes).modes]

    t_slosh, ours = best(lambda: slosh.cylinder_batch(radius, depth, accel, density, args.modes), args.repeat)
    t_numpy, theirs = best(lambda: numpy_cylinder(radius, depth, accel, density, xi), args.repeat)
    for key in theirs:  # the same numbers, to round-off
        scale = np.abs(ours[key]).max()
        assert np.abs(ours[key] - theirs[key]).max() <= 1e-9 * scale, key
    per = lambda t: 1e9 * t / n  # noqa: E731
    print(f"{n} states, {args.modes} modes, best of {args.repeat}")
    print(f"  slosh.cylinder_batch  {per(t_slosh):8.1f} ns/state  ({t_slosh * 1e3:.1f} ms)")
    print(f"  NumPy, same formulas  {per(t_numpy):8.1f} ns/state  ({t_numpy * 1e3:.1f} ms)")
    print(f"  NumPy time / slosh time = {t_numpy / t_slosh:.2f}")


if __name__ == "__main__":
    main()
