#!/usr/bin/env python3
"""The NumPy peer of `benches/cylinder_batch.rs`: the 3-mode flat-cylinder model with I0 over the same 1e6 states,
with the same formulas as the library (memo TM 33-306 Eqs. 22-26 in the overflow-free forms of
crates/slosh/src/analytic/mod.rs, and I/(m a^2) from the three forms of analytic/pitch_fast.rs), one ufunc pass per
operation over all states, as a NumPy user would write it.

    python3 -m venv /tmp/np && /tmp/np/bin/pip install numpy scipy
    /tmp/np/bin/python crates/slosh/benches/numpy_cylinder_batch.py [--repeats 10] [--states 1000000]

Prints ns per state (best and median of the repeats). SciPy is used only to build the tables once (the zeros of
J1' and the Chebyshev pieces of I/(m a^2)), outside the timed part.
"""

import argparse
import math
import statistics
import time

import numpy as np
from scipy.special import jnp_zeros

N_MODES = 3
PI = math.pi

# --- tables, built once (not timed) -------------------------------------------------------------------------------

XI_TABLE = jnp_zeros(1, 400)  # zeros of J1'
XI = XI_TABLE[:N_MODES]


def mcmahon(s):
    """McMahon's expansion of the s-th zero of J1' (A&S 9.5.13), past the table."""
    beta = (s - 0.25) * PI
    return beta - 7.0 / (8.0 * beta) - 1724.0 / (1536.0 * beta**3)


XI_MANY = np.concatenate([XI_TABLE, mcmahon(np.arange(401, 100_001, dtype=float))])


def g_series(t):
    """G(t) = 1/4 + t^2/12 - I/(m a^2) = 8 sum (1 - tanh(y_n)/y_n)/(xi_n^2 (xi_n^2 - 1)), y_n = xi_n t/2 (t >= 1/8),
    with the midpoint-rule tail past 1e5 terms (analytic/pitch.rs)."""
    y = 0.5 * t * XI_MANY
    x2 = XI_MANY * XI_MANY
    terms = (1.0 - np.tanh(y) / y) / (x2 * (x2 - 1.0))
    b = (len(XI_MANY) + 0.25) * PI
    tail = (1.0 / (3.0 * b**3) - 1.0 / (4.0 * 0.5 * t * b**4)) / PI
    return 8.0 * (np.sum(terms[::-1]) + tail)


def middle_table():
    """Degree-8 Chebyshev interpolants of G on 16 pieces per octave over [1/8, 8), as monomials in u in [-1, 1]."""
    pieces = []
    k = np.arange(9)
    angle = PI * (k + 0.5) / 9
    for octave in range(6):
        base = 2.0 ** (-3 + octave)
        width = base / 16
        for piece in range(16):
            lo = base + piece * width
            values = np.array([g_series(lo + 0.5 * width * (1 + math.cos(a))) for a in angle])
            cheb = np.array([np.sum(values * np.cos(j * angle)) for j in k]) * 2 / 9
            cheb[0] /= 2
            pieces.append(np.polynomial.chebyshev.cheb2poly(cheb))
    return np.array(pieces)


def shallow_coefficients():
    """q_k = (32/pi^4) r_k lambda(4 + k)/pi^k (analytic/pitch_fast.rs): r_k of 2 I2/(I0 + I2) from Hankel's series."""

    def hankel(nu2x4):
        a, out = 1.0, [1.0]
        for k in range(1, 16):
            a *= -(nu2x4 - (2 * k - 1) ** 2) / (8.0 * k)
            out.append(a)
        return out

    p0, p2 = hankel(0.0), hankel(16.0)
    r = []
    for k in range(16):
        known = sum(r[j] * (p0[k - j] + p2[k - j]) for j in range(k))
        r.append((2.0 * p2[k] - known) / (p0[0] + p2[0]))
    odd = np.arange(1, 2_000_001, 2, dtype=float)
    lam = [np.sum(odd[::-1] ** -(4 + k)) for k in range(16)]
    return np.array([32.0 / PI**4 * r[k] * lam[k] / PI**k for k in range(16)])


MIDDLE = middle_table()
SHALLOW = shallow_coefficients()
W = 1.0 / (XI_MANY**3 * (XI_MANY**2 - 1.0))
W1, W_REST = W[0], np.sum(W[1:][::-1]) + 1.0 / (4.0 * ((len(XI_MANY) + 0.25) * PI) ** 4 * PI)
INV = 1.0 / (XI * XI - 1.0)
INV_XI = 1.0 / XI


# --- the timed model -----------------------------------------------------------------------------------------------


def inertia_per_mass_a2(t, tanh_half_1):
    """I/(m a^2) of the liquid, t = h/a: shallow asymptotic sum, Chebyshev pieces, deep closed form."""
    f = np.empty_like(t)
    shallow = t < 0.125
    deep = t >= 8.0
    middle = ~(shallow | deep)
    ts = t[shallow]
    acc = np.zeros_like(ts)
    for q in SHALLOW[::-1]:
        acc = acc * ts + q
    f[shallow] = 0.25 + ts * ts / 12.0 - ts * ts * acc
    tm = t[middle]
    mant, expo = np.frexp(tm)  # tm = mant 2^expo, mant in [0.5, 1)
    scaled = (2.0 * mant - 1.0) * 16.0
    piece = np.minimum(scaled.astype(np.int64), 15)
    u = 2.0 * (scaled - piece) - 1.0
    c = MIDDLE[(expo - 1 + 3) * 16 + piece]
    u2 = u * u
    u4 = u2 * u2
    low = (c[:, 0] + c[:, 1] * u) + (c[:, 2] + c[:, 3] * u) * u2
    high = (c[:, 4] + c[:, 5] * u) + (c[:, 6] + c[:, 7] * u) * u2
    f[middle] = 0.25 + tm * tm / 12.0 - (low + high * u4 + c[:, 8] * (u4 * u4))
    td = t[deep]
    f[deep] = td * td / 12.0 - 0.75 + 16.0 / td * (W1 * tanh_half_1[deep] + W_REST)
    return f


def model(a, h, g, rho):
    """The 3-mode model of every state: (omega, mass, height) of shape (3, n), and m0, d0, I0."""
    for name, v in (("tank_radius_m", a), ("depth_m", h), ("accel_m_s2", g), ("density_kg_m3", rho)):
        if not np.all(np.isfinite(v) & (v > 0)):
            raise ValueError(f"{name}: must be finite and positive")
    ratio = h / a
    if not np.all((ratio >= 1e-12) & (ratio <= 1e12)):
        raise ValueError("depth_m: gives a depth/radius ratio outside 1e-12..1e12")
    m = rho * PI * a * a * h
    inv_a = 1.0 / a
    a_over_h = a / h
    n = len(a)
    omega, mass, height = (np.empty((N_MODES, n)) for _ in range(3))
    sum_a = np.zeros(n)
    sum_b = np.zeros(n)
    sum_al = np.zeros(n)
    sum_al2 = np.zeros(n)
    for k in range(N_MODES):
        lam = XI[k] * inv_a
        x = lam * h
        e = np.exp(-x)
        u = np.expm1(-x)
        one_plus_e2 = 1.0 + e * e
        two_plus_u = 2.0 + u
        r = 1.0 / (one_plus_e2 * two_plus_u)
        tanh = -u * two_plus_u * two_plus_u * r
        tanh_half = -u * one_plus_e2 * r
        sech = 2.0 * e * two_plus_u * r
        a_n = 2.0 * (tanh * (INV_XI[k] * a_over_h)) * INV[k]
        b_n = 2.0 * (2.0 * sech - 1.0) * INV[k] * INV_XI[k] * INV_XI[k] * a * a_over_h
        sum_a += a_n
        sum_b += b_n
        if k == 0:
            tanh_half_1 = tanh_half
        height[k] = -2.0 * tanh_half * a * INV_XI[k]
        l = height[k] + 0.5 * h
        sum_al += a_n * l
        sum_al2 += a_n * l * l
        omega[k] = np.sqrt(g * lam * tanh)
        mass[k] = m * a_n
    b = 0.25 * a * a_over_h - 0.5 * h
    fixed_fraction = 1.0 - sum_a
    m0 = m * fixed_fraction
    d0 = (b - sum_b) / fixed_fraction
    liquid = a * a * inertia_per_mass_a2(h * inv_a, tanh_half_1)
    i0 = m * (liquid - sum_al2 - sum_al * sum_al / fixed_fraction)
    return omega, mass, height, m0, d0, i0


# --- the states of the Rust bench, and the timing ------------------------------------------------------------------


def states(count):
    """The fixed-seed xorshift draws of benches/cylinder_batch.rs, in the same order."""
    mask = (1 << 64) - 1
    seed = 0x9E3779B97F4A7C15
    draws = np.empty(3 * count)
    for i in range(3 * count):
        seed ^= (seed << 13) & mask
        seed ^= seed >> 7
        seed ^= (seed << 17) & mask
        draws[i] = (seed >> 11) / float(1 << 53)
    draws = draws.reshape(count, 3)
    return 0.1 + 2.0 * draws[:, 0], 0.01 + 5.0 * draws[:, 1], 1e-3 + 30.0 * draws[:, 2], np.full(count, 1000.0)


def dump(path, a, h, g, rho):
    """The cross-check table of crates/slosh/src/analytic/batch/tests.rs: inputs and every output, 17 significant digits."""
    omega, mass, height, m0, d0, i0 = model(a, h, g, rho)
    columns = ["radius_m", "depth_m", "accel_m_s2", "density_kg_m3"]
    columns += [f"{q}_{k + 1}" for k in range(N_MODES) for q in ("omega_rad_s", "mass_kg", "height_m")]
    columns += ["fixed_mass_kg", "fixed_height_m", "fixed_inertia_kg_m2"]
    with open(path, "w") as out:
        out.write(",".join(columns) + "\n")
        for i in range(len(a)):
            row = [a[i], h[i], g[i], rho[i]]
            row += [v[k, i] for k in range(N_MODES) for v in (omega, mass, height)]
            row += [m0[i], d0[i], i0[i]]
            out.write(",".join(f"{v:.17g}" for v in row) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--states", type=int, default=1_000_000)
    parser.add_argument("--repeats", type=int, default=10)
    parser.add_argument("--dump", metavar="CSV", help="write the first 64 states and their model, and stop")
    args = parser.parse_args()
    a, h, g, rho = states(args.states)
    if args.dump:
        # The first 60 states and four more from the shallow and deep forms of I/(m a^2).
        extra = np.array([1e-4, 0.05, 20.0, 1e3])
        dump(
            args.dump,
            np.concatenate([a[:60], np.ones(4)]),
            np.concatenate([h[:60], extra]),
            np.concatenate([g[:60], np.full(4, 9.80665)]),
            np.concatenate([rho[:60], np.full(4, 1000.0)]),
        )
        return
    model(a[:1000], h[:1000], g[:1000], rho[:1000])  # warm-up
    times = []
    for _ in range(args.repeats):
        start = time.perf_counter()
        omega, _, _, _, d0, _ = model(a, h, g, rho)
        times.append(time.perf_counter() - start)
    per_state = [t / args.states * 1e9 for t in times]
    print(
        f"numpy {np.__version__}: 3-mode cylinder model with I0, {args.states} states: "
        f"best {min(per_state):.1f} ns per state, median {statistics.median(per_state):.1f} ns "
        f"({args.repeats} runs; checksum {omega[0, 0] + d0[-1]:.12g})"
    )


if __name__ == "__main__":
    main()
