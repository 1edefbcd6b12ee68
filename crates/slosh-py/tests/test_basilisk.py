"""Basilisk (bsk 2.12.1): the Python export equals `slosh export basilisk`'s file, the effectors `SloshVehicle`
attaches slosh at the model's omega_n with its m_n, `update` sets them to a later time, and the burn example runs."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

import slosh
from conftest import REPO

pytest.importorskip("Basilisk.simulation.linearSpringMassDamper")
from Basilisk.simulation import spacecraft  # noqa: E402
from Basilisk.utilities import SimulationBaseClass, macros, pythonVariableLogger  # noqa: E402

from slosh.basilisk import SloshVehicle, records  # noqa: E402

MISSION = REPO / "examples" / "basilisk" / "voyager-1973-geometry.toml"


@pytest.fixture(scope="module")
def export():
    return slosh.fly(MISSION, n_modes=3, step_s=60.0).basilisk()


def test_export_equals_cli_file(export, cli, tmp_path):
    out = tmp_path / "export.json"
    code, _, err = cli("export", "basilisk", str(MISSION), "--step", "60s", "--out", str(out))
    assert code == 0, err
    assert json.loads(out.read_text()) == export


def zero_crossing_omega(t, x):
    s = np.signbit(x)
    idx = np.nonzero(s[1:] != s[:-1])[0]
    crossings = [t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i]) for i in idx if x[i + 1] != x[i]]
    return math.pi * (len(crossings) - 1) / (crossings[-1] - crossings[0])


def simulate(record, tanks, hold_mass, hold_inertia, displaced, omega):
    """6 periods at 200 steps a period; the displaced particle (tank index, mode index) starts 1 mm off."""
    dt = 2 * math.pi / omega / 200
    sim = SimulationBaseClass.SimBaseClass()
    sim.CreateNewProcess("p").addTask(sim.CreateNewTask("t", macros.sec2nano(dt)))
    sc = spacecraft.Spacecraft()
    vehicle = SloshVehicle(sim, "t", sc, record, tanks=tanks)
    sc.hub.mHub = sc.hub.mHub * hold_mass
    sc.hub.IHubPntBc_B = (np.array(sc.hub.IHubPntBc_B) * hold_inertia).tolist()
    particle = vehicle.tanks[displaced[0]][1][displaced[1]]
    particle.rhoInit = 1e-3
    sim.AddModelToTask("t", sc)
    dyn = sc.dynManager
    log = pythonVariableLogger.PythonVariableLogger(
        {"rho": lambda _: dyn.getStateObject(particle.nameOfRhoState).getState()[0][0],
         "mass": lambda _: dyn.getStateObject(particle.nameOfMassState).getState()[0][0]})
    sim.AddModelToTask("t", log)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(6 * 2 * math.pi / omega))
    sim.ExecuteSimulation()
    return log.times() * 1e-9, np.array(log["rho"]), np.array(log["mass"]), vehicle, particle


def test_free_slosh_has_the_model_omega_and_mass(export):
    """As examples/basilisk/free_slosh.py, with the effectors `SloshVehicle` attaches (record 0, oxidizer-1,
    mode 1). Tolerances as there: frequency 1e-5 relative (RK4 at T/200, interpolated crossings, the held hub's
    1e-6), masses read back 1e-9, the recoil mass m = M (1 - w^2/w_c^2) 4 (M/m) 1e-5."""
    record = export["records"][0]
    names = [t["tank"] for t in record["tanks"]]
    k = names.index("oxidizer-1")
    spring = record["tanks"][k]["spring_mass_dampers"][0]
    omega, mass = spring["omega_rad_s"], spring["mass_init_kg"]
    t, rho, m, _, particle = simulate(record, None, 1e6, 1e6, (k, 0), omega)
    held = zero_crossing_omega(t, rho)
    assert abs(held - omega) < 1e-5 * omega
    assert abs(m[-1] - mass) < 1e-9 * mass
    assert abs(particle.massToTotalTankMassRatio - spring["mass_to_total_tank_mass_ratio"]) < 1e-9

    # One particle; the rest of its tank and the other tanks rigid at their liquid's centre of mass; hub free to
    # translate (inertia held, so it does not rotate).
    tanks = []
    for j, tank in enumerate(record["tanks"]):
        if j == k:
            rest = tank["liquid_mass_kg"] - mass
            z = (tank["liquid_mass_kg"] * tank["liquid_cg_position_b_m"][2] - mass * spring["r_pb_b_m"][2]) / rest
            tanks.append({**tank, "fixed_mass_kg": rest, "fixed_position_b_m": tank["bottom_position_b_m"][:2] + [z],
                          "spring_mass_dampers": [spring]})
        else:
            tanks.append({**tank, "fixed_mass_kg": tank["liquid_mass_kg"],
                          "fixed_position_b_m": tank["liquid_cg_position_b_m"], "spring_mass_dampers": []})
    t, rho, _, _, _ = simulate(record, tanks, 1.0, 1e6, (k, 0), omega)
    coupled = zero_crossing_omega(t, rho)
    total = record["vehicle_mass_kg"]
    recoil = total * (1 - (held / coupled) ** 2)
    assert abs(recoil - mass) < 4 * (total / mass) * 1e-5 * mass


def test_update_sets_a_later_time(export):
    burn = records(export, "retro")
    first, last = burn[0], burn[-1]
    sim = SimulationBaseClass.SimBaseClass()
    sim.CreateNewProcess("p").addTask(sim.CreateNewTask("t", macros.sec2nano(0.01)))
    sc = spacecraft.Spacecraft()
    vehicle = SloshVehicle(sim, "t", sc, first)
    sim.AddModelToTask("t", sc)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(0.05))
    sim.ExecuteSimulation()
    vehicle.update(last)
    sim.ConfigureStopTime(macros.sec2nano(0.1))
    sim.ExecuteSimulation()
    for tank_record, (tank, particles) in zip(last["tanks"], vehicle.tanks):
        state = sc.dynManager.getStateObject(tank.getNameOfMassState()).getState()[0][0]
        assert state == tank_record["fixed_mass_kg"]
        for particle, p in zip(particles, tank_record["spring_mass_dampers"]):
            assert particle.k == p["k_n_m"]
            assert sc.dynManager.getStateObject(particle.nameOfMassState).getState()[0][0] == p["mass_init_kg"]
    assert burn[-1]["tanks"][0]["liquid_mass_kg"] < burn[0]["tanks"][0]["liquid_mass_kg"]


def test_pendulum_scheme_attaches(export):
    record = export["records"][0]
    sim = SimulationBaseClass.SimBaseClass()
    sim.CreateNewProcess("p").addTask(sim.CreateNewTask("t", macros.sec2nano(0.01)))
    sc = spacecraft.Spacecraft()
    vehicle = SloshVehicle(sim, "t", sc, record, scheme="pendulum")
    sim.AddModelToTask("t", sc)
    sim.InitializeSimulation()
    sim.ConfigureStopTime(macros.sec2nano(0.05))
    sim.ExecuteSimulation()
    pendulum = vehicle.tanks[0][1][0]
    assert pendulum.pendulumRadius == record["tanks"][0]["spherical_pendulums"][0]["pendulum_radius_m"]


def test_model_effectors_match_the_export(export):
    """A tank record built from a MechanicalModel and the tank's bottom equals the export's for that tank."""
    from slosh.basilisk import model_effectors

    flight = slosh.fly(MISSION, n_modes=3, step_s=60.0)
    record = export["records"][0]
    tank = record["tanks"][0]
    built = model_effectors(flight.model(record["maneuver"], tank["tank"], record["t_s"]), tank["bottom_position_b_m"])
    for key in ("k_n_m", "c_n_s_m", "mass_init_kg", "r_pb_b_m", "p_hat_b"):
        assert [s[key] for s in built["spring_mass_dampers"]] == [s[key] for s in tank["spring_mass_dampers"]], key
    for key in ("pendulum_radius_m", "d_b_m"):
        assert [s[key] for s in built["spherical_pendulums"]] == [s[key] for s in tank["spherical_pendulums"]], key
    assert built["fixed_mass_kg"] == tank["fixed_mass_kg"]
    assert built["fixed_position_b_m"] == tank["fixed_position_b_m"]


def test_burn_drain_example_runs(tmp_path):
    done = subprocess.run([sys.executable, str(REPO / "examples" / "python" / "burn_drain.py"), "--out",
                           str(tmp_path), "--duration", "30", "--dt", "0.02"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    result = json.loads((tmp_path / "burn-drain.json").read_text())
    assert (tmp_path / "burn-drain.png").stat().st_size > 10_000
    assert result["m_1_end_kg"] < result["m_1_start_kg"]
    assert all(math.isfinite(r["max_abs_pitch_deg"]) for r in result["runs"].values())
