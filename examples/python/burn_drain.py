#!/usr/bin/env python3
"""A thrusting burn in Basilisk whose slosh parameters follow slosh's timeline as the burn drains the tanks.

The voyager-1973 retro (2 km/s at 46.7 kN, 270.6 s; examples/basilisk/voyager-1973-geometry.toml gives the
vehicle layout, assumed) is flown twice in Basilisk with the planar LinearSpringMassDamper model of every tank:

- drained: every output time (1 s) `SloshVehicle.update` sets the particles' masses, springs, dampers and
  positions and the tanks' fixed masses to slosh's model at that time (piecewise constant over each second);
- fixed: the parameters of the burn's start throughout, the tanks never lighter.

Both runs: thrust along +z_B through the tank axis, a thrust misalignment of `--offset` giving a constant pitch
torque T * offset about y_B, the first mode's particles 1 cm off at ignition (slosh left from before the burn), and
each mode's own damping from the mission file (none: undamped slosh), and
an MRP PD attitude controller (Basilisk's mrpFeedback, about 0.5 rad/s bandwidth) holding the inertial attitude.
Writes burn-drain.png (pitch angle and rate of both runs, and omega_1 and the slosh mass they were given) and
burn-drain.json (the measured pitch-rate oscillation frequency per window against slosh's omega_1 and
omega_2).

Usage: burn_drain.py [--out DIR] [--duration S] [--dt S] [--offset M]
"""

import argparse
import json
import math
import os
import sys

import numpy as np

import slosh
from slosh.basilisk import SloshVehicle, hub_properties, records

HERE = os.path.dirname(os.path.abspath(__file__))
MISSION = os.path.join(HERE, "..", "basilisk", "voyager-1973-geometry.toml")
MANEUVER = "retro"


def pitch_inertia_estimate(record):
    """The vehicle's inertia for the controller's gains: the hub's plus every tank's liquid as a point mass at its
    centre of mass, about the vehicle's centre of mass (a design estimate, not the plant)."""
    mass, cg, inertia = hub_properties(record["mass_items"])
    c = np.array(record["vehicle_cg_position_b_m"])
    inertia = inertia + mass * ((cg - c) @ (cg - c) * np.eye(3) - np.outer(cg - c, cg - c))
    for tank in record["tanks"]:
        r = np.array(tank["liquid_cg_position_b_m"]) - c
        inertia += tank["liquid_mass_kg"] * (r @ r * np.eye(3) - np.outer(r, r))
    return inertia


def run(burn, thrust_n, offset_m, dt_s, drained):
    """One Basilisk run through the records `burn`; returns t, pitch (rad), pitch rate (rad/s)."""
    from Basilisk.architecture import messaging
    from Basilisk.fswAlgorithms import attTrackingError, inertial3D, mrpFeedback
    from Basilisk.simulation import extForceTorque, simpleNav, spacecraft
    from Basilisk.utilities import SimulationBaseClass, macros

    sim = SimulationBaseClass.SimBaseClass()
    sim.CreateNewProcess("process").addTask(sim.CreateNewTask("task", macros.sec2nano(dt_s)))
    sc = spacecraft.Spacecraft()
    sc.ModelTag = "voyager"
    first = burn[0]
    vehicle = SloshVehicle(sim, "task", sc, first, scheme="spring")
    for _, particles in vehicle.tanks:
        particles[0].rhoInit = 0.01  # mode 1 of every tank 1 cm off at ignition
    sim.AddModelToTask("task", sc)

    force = extForceTorque.ExtForceTorque()
    force.ModelTag = "engine"
    force.extForce_B = [[0.0], [0.0], [thrust_n]]
    force.extTorquePntB_B = [[0.0], [thrust_n * offset_m], [0.0]]
    sc.addDynamicEffector(force)
    sim.AddModelToTask("task", force)

    nav = simpleNav.SimpleNav()
    nav.scStateInMsg.subscribeTo(sc.scStateOutMsg)
    reference = inertial3D.inertial3D()
    reference.sigma_R0N = [0.0, 0.0, 0.0]
    error = attTrackingError.attTrackingError()
    error.attRefInMsg.subscribeTo(reference.attRefOutMsg)
    error.attNavInMsg.subscribeTo(nav.attOutMsg)
    inertia = pitch_inertia_estimate(first)
    config = messaging.VehicleConfigMsgPayload()
    config.ISCPntB_B = inertia.reshape(-1).tolist()
    config_msg = messaging.VehicleConfigMsg().write(config)
    control = mrpFeedback.mrpFeedback()
    control.guidInMsg.subscribeTo(error.attGuidOutMsg)
    control.vehConfigInMsg.subscribeTo(config_msg)
    # I theta'' = -K theta / 4 - P theta' (MRP sigma ~ theta / 4): bandwidth 0.5 rad/s, damping ratio 0.7.
    bandwidth, zeta, i_yy = 0.5, 0.7, inertia[1, 1]
    control.K, control.P, control.Ki = 4 * i_yy * bandwidth**2, 2 * zeta * bandwidth * i_yy, -1.0
    force.cmdTorqueInMsg.subscribeTo(control.cmdTorqueOutMsg)
    for model in (nav, reference, error, control):
        sim.AddModelToTask("task", model)
    log = sc.scStateOutMsg.recorder()
    sim.AddModelToTask("task", log)

    sim.InitializeSimulation()
    if drained:
        vehicle.follow(burn)
    else:
        sim.ConfigureStopTime(macros.sec2nano(burn[-1]["t_s"] - burn[0]["t_s"]))
        sim.ExecuteSimulation()
    t = log.times() * 1e-9
    sigma = np.array(log.sigma_BN)
    omega = np.array(log.omega_BN_B)
    return t, 4 * np.arctan(sigma[:, 1]), omega[:, 1], vehicle


def oscillation_omega(t, x, t0, t1, floor):
    """Circular frequency of x in [t0, t1] from its zero crossings after removing a linear trend; None where the
    oscillation's amplitude is below `floor` (decayed into the integrator's round-off)."""
    keep = (t >= t0) & (t <= t1)
    tt, xx = t[keep], x[keep]
    xx = xx - np.polyval(np.polyfit(tt, xx, 1), tt)
    if np.abs(xx).max() < floor:
        return None
    s = np.signbit(xx)
    idx = np.nonzero(s[1:] != s[:-1])[0]
    crossings = [tt[i] - xx[i] * (tt[i + 1] - tt[i]) / (xx[i + 1] - xx[i]) for i in idx if xx[i + 1] != xx[i]]
    if len(crossings) < 3:
        return None
    return math.pi * (len(crossings) - 1) / (crossings[-1] - crossings[0])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=".", help="output directory (default .)")
    parser.add_argument("--duration", type=float, help="simulate this much of the burn, s (default: all of it)")
    parser.add_argument("--dt", type=float, default=0.01, help="integration step, s (default 0.01)")
    parser.add_argument("--offset", type=float, default=0.005, help="thrust misalignment, m (default 0.005)")
    args = parser.parse_args()

    flight = slosh.fly(MISSION, n_modes=3, step_s=1.0)
    # Each mode's own zeta from the mission file: none is given there, so the slosh is undamped and the oscillation
    # started at ignition lasts through the burn, where its frequency can be followed.
    export = flight.basilisk()
    burn = records(export, MANEUVER)
    summary = next(m for m in flight.summary()["maneuvers"] if m["name"] == MANEUVER)
    end_s = burn[-1]["t_s"] if args.duration is None else min(args.duration, burn[-1]["t_s"])
    burn = [r for r in burn if r["t_s"] <= end_s]

    results = {}
    for name, drained in (("drained", True), ("fixed", False)):
        t, pitch, rate, _ = run(burn, summary["thrust_n"], args.offset, args.dt, drained)
        results[name] = (t, pitch, rate)

    # slosh's omega_1 and slosh mass of oxidizer-1 over the burn, as the drained run was given them
    tank = "oxidizer-1"
    times = np.array([r["t_s"] for r in burn])
    spring = [next(x for x in r["tanks"] if x["tank"] == tank)["spring_mass_dampers"][0] for r in burn]
    omega_1 = np.array([s["omega_rad_s"] for s in spring])
    omega_2 = np.array([next(x for x in r["tanks"] if x["tank"] == tank)["spring_mass_dampers"][1]["omega_rad_s"]
                        for r in burn])
    mass_1 = np.array([s["mass_init_kg"] for s in spring])

    window = min(20.0, end_s / 3)
    windows = [(w0, w0 + window) for w0 in np.arange(0.0, end_s - window + 1e-9, window)]
    table = []
    for w0, w1 in windows:
        row = {"from_t_s": w0, "to_t_s": w1,
               "slosh_omega_1_rad_s": float(np.interp(0.5 * (w0 + w1), times, omega_1)),
               "slosh_omega_2_rad_s": float(np.interp(0.5 * (w0 + w1), times, omega_2))}
        for name, (t, _, rate) in results.items():
            floor = 1e-3 * np.abs(rate).max()
            row[f"{name}_pitch_rate_omega_rad_s"] = oscillation_omega(t, rate, w0, w1, floor)
        table.append(row)

    os.makedirs(args.out, exist_ok=True)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 1, figsize=(10, 9), sharex=True)
    for name, style in (("fixed", dict(color="tab:orange", lw=0.8)), ("drained", dict(color="tab:blue", lw=0.8))):
        t, pitch, rate = results[name]
        label = "parameters fixed at ignition" if name == "fixed" else "parameters from slosh's timeline"
        axes[0].plot(t, np.degrees(pitch), label=label, **style)
        axes[1].plot(t, np.degrees(rate), label=label, **style)
    axes[0].set_ylabel("pitch angle (deg)")
    axes[1].set_ylabel("pitch rate (deg/s)")
    t, _, rate = results["drained"]
    late = np.degrees(np.abs(rate[t > 15.0])).max() if (t > 15.0).any() else None
    if late:
        axes[1].set_ylim(-1.5 * late, 1.5 * late)  # the slosh oscillation after the step's transient
        axes[1].set_title("pitch rate after the transient (the first seconds peak at "
                          f"{np.degrees(np.abs(rate).max()):.2f} deg/s, off scale)", fontsize=9)
    axes[0].legend(loc="upper right")
    axes[0].set_title(f"voyager-1973 retro in Basilisk: thrust {summary['thrust_n'] / 1e3:.1f} kN, "
                      f"misalignment {args.offset * 1e3:.0f} mm, MRP PD attitude control")
    axes[2].plot(times, omega_1, color="tab:blue", label=f"{tank} omega_1 (slosh timeline)")
    axes[2].axhline(omega_1[0], color="tab:orange", ls="--", label="omega_1 fixed at ignition")
    axes[2].set_ylabel("omega_1 (rad/s)")
    axes[2].set_xlabel("time from ignition (s)")
    twin = axes[2].twinx()
    twin.plot(times, mass_1, color="tab:green", label=f"{tank} m_1")
    twin.set_ylabel("m_1 (kg)", color="tab:green")
    axes[2].legend(loc="lower left")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    png = os.path.join(args.out, "burn-drain.png")
    fig.savefig(png, dpi=110)

    t_end = {name: {"pitch_deg": float(np.degrees(r[1][-1])), "max_abs_pitch_deg": float(np.degrees(np.abs(r[1]).max())),
                    "max_abs_rate_deg_s": float(np.degrees(np.abs(r[2]).max()))} for name, r in results.items()}
    result = {"maneuver": MANEUVER, "duration_s": end_s, "dt_s": args.dt, "offset_m": args.offset,
              "thrust_n": summary["thrust_n"], "tank": tank, "omega_1_start_rad_s": float(omega_1[0]),
              "omega_1_end_rad_s": float(omega_1[-1]), "m_1_start_kg": float(mass_1[0]),
              "m_1_end_kg": float(mass_1[-1]), "windows": table, "runs": t_end}
    with open(os.path.join(args.out, "burn-drain.json"), "w") as f:
        json.dump(result, f, indent=1)
        f.write("\n")
    print(f"{MANEUVER}: {end_s:.1f} s at dt {args.dt} s; {tank} omega_1 {omega_1[0]:.4f} -> {omega_1[-1]:.4f} rad/s, "
          f"m_1 {mass_1[0]:.1f} -> {mass_1[-1]:.1f} kg")
    print("  window (s)      slosh omega_1  omega_2   pitch-rate oscillation, drained   fixed   (rad/s)")
    for row in table:
        d, fx = row["drained_pitch_rate_omega_rad_s"], row["fixed_pitch_rate_omega_rad_s"]
        print(f"  {row['from_t_s']:6.1f}-{row['to_t_s']:6.1f}   {row['slosh_omega_1_rad_s']:.4f}"
              f"         {row['slosh_omega_2_rad_s']:.4f}"
              f"          {d if d is None else f'{d:.4f}'}                   {fx if fx is None else f'{fx:.4f}'}")
    for name, r in t_end.items():
        print(f"  {name:8s} max |pitch| {r['max_abs_pitch_deg']:.4f} deg, max |rate| {r['max_abs_rate_deg_s']:.4f} deg/s")
    print(f"wrote {png} and burn-drain.json")
    return 0


if __name__ == "__main__":
    sys.exit(main())
