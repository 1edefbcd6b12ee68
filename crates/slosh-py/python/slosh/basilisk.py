"""Slosh effectors on a Basilisk spacecraft, from slosh's models, and kept up to date as a burn drains the tanks.

Needs Basilisk (`pip install bsk==2.12.1`, the version tested). The parameters are the library's (`Flight.basilisk()`
gives the same file as `slosh export basilisk`); this module only sets Basilisk's fields from them.

Frames (the export's): B is the mission file's body frame, z_B along the thrust acceleration (the tanks' "up"), x_B
lateral in the pitch plane, y_B = z_B x x_B. A point h above a tank's bottom lies at `bottom_position_b_m + h z_B`.
SI units: kg, m, N/m, N s/m.

- `spring` scheme: one `LinearSpringMassDamper` per mode along x_B (`pHat_B`), spring k_n = m_n omega_n^2 and
  damper c_n at the mode's height; the fixed mass m_0 in a `FuelTank` (a point mass, `FuelTankModelConstantVolume`
  with radius 0) at the CG-preserving height, with the particles pushed onto the tank. Exact in the pitch plane.
- `pendulum` scheme: one `SphericalPendulum` per mode (length L_n = g/omega_n^2, hinge L_n above the mass,
  `pHat_01` = -z_B, `pHat_02` = x_B), with the same fixed mass; right in every lateral direction, but it swings at
  omega_n only under the settling acceleration, which the simulation must apply (thrust).

`SloshVehicle.update(record)` sets every effector to another output time of the same maneuver between simulation
chunks: the particles' and the tank's mass states, k, c and positions (springs), or L, d and D (pendulums).
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["SloshVehicle", "hub_properties", "records", "model_effectors"]


def _column(v) -> list[list[float]]:
    return [[float(x)] for x in v]


def records(export: dict, maneuver: str) -> list[dict]:
    """The output-time records of one maneuver of a `Flight.basilisk()` export, in time order."""
    chosen = [r for r in export["records"] if r["maneuver"] == maneuver]
    if not chosen:
        known = sorted({r["maneuver"] for r in export["records"]})
        raise ValueError(f"maneuver '{maneuver}': no records (maneuvers with records: {', '.join(known)})")
    return chosen


def hub_properties(items: list[dict]) -> tuple[float, np.ndarray, np.ndarray]:
    """Mass, centre of mass and inertia about it of a record's dry mass items, as point masses each with its own
    inertia. The export gives each item's pitch inertia only; it is taken as isotropic here (an assumption of this
    helper, as in examples/basilisk/free_slosh.py)."""
    mass = sum(i["mass_kg"] for i in items)
    if mass <= 0:
        raise ValueError("mass_items: the record has no dry mass for the hub")
    cg = sum(i["mass_kg"] * np.array(i["position_b_m"]) for i in items) / mass
    inertia = np.zeros((3, 3))
    for i in items:
        r = np.array(i["position_b_m"]) - cg
        inertia += i["mass_kg"] * (r @ r * np.eye(3) - np.outer(r, r)) + i["pitch_inertia_kg_m2"] * np.eye(3)
    return mass, cg, inertia


def model_effectors(model: Any, bottom_position_b_m, damping_ratio: float | None = None) -> dict:
    """One tank record in the export's form from a `MechanicalModel` and the position of the tank's bottom in B
    (the tank axis along z_B): what `SloshVehicle` attaches. Heights, springs, dampers and pendulum lengths are the
    model's (`MechanicalModel.to_dict()`); `damping_ratio` overrides every mode's zeta via the library."""
    record = model.to_dict()
    bottom = np.asarray(bottom_position_b_m, dtype=float)
    z = np.array([0.0, 0.0, 1.0])
    at = lambda h: (bottom + h * z).tolist()  # noqa: E731 - a point h above the bottom, on the axis
    tf_zeta = None if damping_ratio is None else model.state_space(damping_ratio)["damping_ratios"]
    springs, pendulums = [], []
    for k, mode in enumerate(record["modes"]):
        if mode["mass_kg"] <= 0 or mode["omega_rad_s"] <= 0:
            continue
        zeta = mode["damping_ratio"] if tf_zeta is None else tf_zeta[k]
        c = 2 * zeta * mode["mass_kg"] * mode["omega_rad_s"] if tf_zeta is not None else mode["damper_n_s_m"]
        springs.append({"mode": mode["n"], "omega_rad_s": mode["omega_rad_s"], "damping_ratio": zeta,
                        "k_n_m": mode["spring_n_m"], "c_n_s_m": c, "mass_init_kg": mode["mass_kg"],
                        "r_pb_b_m": at(mode["height_above_bottom_m"]), "p_hat_b": [1.0, 0.0, 0.0]})
        pendulums.append({"mode": mode["n"], "omega_rad_s": mode["omega_rad_s"], "damping_ratio": zeta,
                          "pendulum_radius_m": mode["pendulum_length_m"], "mass_init_kg": mode["mass_kg"],
                          "d_b_m": at(mode["hinge_height_above_bottom_m"]),
                          "damping_matrix_n_s_m": (c * np.eye(3)).tolist(),
                          "p_hat_01_b": [0.0, 0.0, -1.0], "p_hat_02_b": [1.0, 0.0, 0.0], "p_hat_03_b": [0.0, -1.0, 0.0],
                          "bob_position_b_m": at(mode["height_above_bottom_m"])})
    return {"tank": "tank", "liquid_mass_kg": record["liquid_mass_kg"], "bottom_position_b_m": bottom.tolist(),
            "fixed_mass_kg": record["fixed_mass_kg"],
            "fixed_position_b_m": at(record["fixed_height_cg_preserving_above_bottom_m"]),
            "spring_mass_dampers": springs, "spherical_pendulums": pendulums}


class SloshVehicle:
    """The slosh effectors of every tank of one export record, attached to a Basilisk spacecraft.

    `scheme` is "spring" (planar LinearSpringMassDamper particles) or "pendulum" (SphericalPendulum). With
    `hub=True` the spacecraft's hub is set from the record's dry mass items (`hub_properties`). Every Basilisk object
    made is kept referenced here (SWIG objects must outlive the simulation).
    """

    def __init__(self, sim, task_name: str, spacecraft, record: dict, scheme: str = "spring", hub: bool = True,
                 tanks: list[dict] | None = None):
        from Basilisk.simulation import fuelTank, linearSpringMassDamper, sphericalPendulum

        if scheme not in ("spring", "pendulum"):
            raise ValueError(f"scheme '{scheme}': must be \"spring\" or \"pendulum\"")
        self.scheme, self.spacecraft, self.sim = scheme, spacecraft, sim
        self.keep: list[Any] = []
        self.tanks: list[tuple[Any, list[Any]]] = []
        if hub:
            mass, cg, inertia = hub_properties(record["mass_items"])
            spacecraft.hub.mHub = mass
            spacecraft.hub.r_BcB_B = _column(cg)
            spacecraft.hub.IHubPntBc_B = inertia.tolist()
        for tank_record in tanks if tanks is not None else record["tanks"]:
            tank = fuelTank.FuelTank()
            tank.ModelTag = f"tank-{tank_record['tank']}"
            model = fuelTank.FuelTankModelConstantVolume()
            model.propMassInit = float(tank_record["fixed_mass_kg"])
            model.r_TcT_TInit = _column([0, 0, 0])
            model.radiusTankInit = 0.0
            tank.setTankModel(model)
            tank.setR_TB_B(_column(tank_record["fixed_position_b_m"]))
            spacecraft.addStateEffector(tank)  # before its particles, as Basilisk requires
            sim.AddModelToTask(task_name, tank)
            particles = []
            for p in self._parameters(tank_record):
                particle = (linearSpringMassDamper.LinearSpringMassDamper() if scheme == "spring"
                            else sphericalPendulum.SphericalPendulum())
                self._set(particle, p)
                particle.massInit = float(p["mass_init_kg"])
                tank.pushFuelSloshParticle(particle)
                spacecraft.addStateEffector(particle)
                particles.append(particle)
            self.keep += [tank, model, *particles]
            self.tanks.append((tank, particles))

    def _parameters(self, tank_record: dict) -> list[dict]:
        return tank_record["spring_mass_dampers" if self.scheme == "spring" else "spherical_pendulums"]

    def _set(self, particle, p: dict) -> None:
        if self.scheme == "spring":
            particle.k = float(p["k_n_m"])
            particle.c = float(p["c_n_s_m"])
            particle.r_PB_B = _column(p["r_pb_b_m"])
            particle.pHat_B = _column(p["p_hat_b"])
        else:
            particle.pendulumRadius = float(p["pendulum_radius_m"])
            particle.d = _column(p["d_b_m"])
            particle.D = [list(map(float, row)) for row in p["damping_matrix_n_s_m"]]
            particle.pHat_01 = _column(p["p_hat_01_b"])
            particle.pHat_02 = _column(p["p_hat_02_b"])
            particle.pHat_03 = _column(p["p_hat_03_b"])

    def _state(self, name: str):
        return self.spacecraft.dynManager.getStateObject(name)

    def update(self, record: dict, tanks: list[dict] | None = None) -> None:
        """Sets every effector to `record` (another output time, same tanks and live modes): between
        `ExecuteSimulation` chunks, after `InitializeSimulation`. Masses are set as Basilisk states (the mass a
        chunk starts with), the rest as parameters; the particles' displacements and rates carry on."""
        tank_records = tanks if tanks is not None else record["tanks"]
        if len(tank_records) != len(self.tanks):
            raise ValueError(f"record: {len(tank_records)} tanks, the vehicle has {len(self.tanks)}")
        for tank_record, (tank, particles) in zip(tank_records, self.tanks):
            parameters = self._parameters(tank_record)
            if len(parameters) != len(particles):
                raise ValueError(f"tank '{tank_record['tank']}': {len(parameters)} live modes at this time, the "
                                 f"vehicle was built with {len(particles)}")
            self._state(tank.getNameOfMassState()).setState([[float(tank_record["fixed_mass_kg"])]])
            tank.setR_TB_B(_column(tank_record["fixed_position_b_m"]))
            for particle, p in zip(particles, parameters):
                self._set(particle, p)
                self._state(particle.nameOfMassState).setState([[float(p["mass_init_kg"])]])

    def follow(self, burn: list[dict], stop_s: float | None = None) -> None:
        """Runs the simulation through a maneuver's records (`records(export, name)`), one chunk per output time:
        before each chunk the effectors are set to the record at its start, then the simulation runs to the next
        record's time (simulation time 0 at the first record; after `InitializeSimulation`). Stops at `stop_s`
        (from the first record) if given."""
        from Basilisk.utilities import macros

        t0 = burn[0]["t_s"]
        for now, later in zip(burn, burn[1:]):
            if stop_s is not None and now["t_s"] - t0 >= stop_s:
                break
            self.update(now)
            end = later["t_s"] - t0 if stop_s is None else min(later["t_s"] - t0, stop_s)
            self.sim.ConfigureStopTime(macros.sec2nano(end))
            self.sim.ExecuteSimulation()
