"""Transfer functions, state spaces and the pitch-plane loop as python-control objects.

With python-control installed (`pip install control`) these return `control.StateSpace` and
`control.TransferFunction`; without it, plain NumPy matrices (a dict) and coefficient arrays. Every matrix and
coefficient is the Rust library's; python-control only holds them.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ._slosh import MechanicalModel, Stability

__all__ = ["closed_loop", "loop_gain", "pitch_plant", "state_space", "transfer_function"]


def _control():
    try:
        import control
    except ImportError:
        return None
    return control


def _system(a, b, c, d, inputs, outputs, states):
    control = _control()
    matrices = {"A": np.asarray(a, float), "B": np.asarray(b, float), "C": np.asarray(c, float),
                "D": np.asarray(d, float)}
    if control is None:
        return {**matrices, "inputs": inputs, "outputs": outputs, "states": states}
    return control.ss(matrices["A"], matrices["B"], matrices["C"], matrices["D"],
                      inputs=inputs, outputs=outputs, states=states)


def state_space(model: MechanicalModel, damping_ratio: float | None = None) -> Any:
    """The tank's model with input the lateral tank acceleration (m/s^2) and outputs the force (N) and the moment
    about the free-surface centre (N m), states [u_1, du_1/dt, ...] (memo Eqs. A-125, A-126); as `slosh tf`."""
    ss = model.state_space(damping_ratio)
    return _system(ss["a"], ss["b"], ss["c"], ss["d"], [ss["input"]], ss["outputs"], ss["states"])


def transfer_function(model: MechanicalModel, reaction: str = "force", excitation: str = "acceleration",
                      damping_ratio: float | None = None) -> Any:
    """F/a0 (kg), M/a0 (kg m), F/x0 (N/m) or M/x0 (N) of the model (memo Eq. A-129): a `control.TransferFunction`,
    or (numerator, denominator) coefficient arrays, highest power first, without python-control."""
    tf = model.transfer_function(reaction, excitation, damping_ratio)
    num, den = np.asarray(tf["numerator_descending"]), np.asarray(tf["denominator_descending"])
    control = _control()
    return (num, den) if control is None else control.tf(num, den)


def _states(loop: dict) -> list[str]:
    names = []
    for state in loop["states"]:
        kind = state["kind"]
        names.append(f"{kind}_{state['coordinate']}" if "coordinate" in state else kind)
    return names


def pitch_plant(stability: Stability, index: int) -> Any:
    """The open-loop pitch plane at analysed point `index`: dx/dt = A x + B delta_c, input the gimbal command
    (rad), outputs every state (control/plant.rs)."""
    loop = stability.loop_model(index)
    n = len(loop["states"])
    names = _states(loop)
    return _system(loop["a_open"], np.reshape(loop["b"], (n, 1)), np.eye(n), np.zeros((n, 1)),
                   ["gimbal_command_rad"], names, names)


def closed_loop(stability: Stability, index: int) -> Any:
    """The closed loop A + B K at point `index`, input a gimbal command added to the autopilot's, outputs every
    state; its poles are those of `slosh stability`."""
    loop = stability.loop_model(index)
    n = len(loop["states"])
    names = _states(loop)
    return _system(loop["a_closed"], np.reshape(loop["b"], (n, 1)), np.eye(n), np.zeros((n, 1)),
                   ["gimbal_command_rad"], names, names)


def loop_gain(stability: Stability, index: int) -> Any:
    """The loop broken at the actuator input, K (sI - A)^-1 B: the open loop whose margins `slosh stability`
    reports."""
    loop = stability.loop_model(index)
    n = len(loop["states"])
    return _system(loop["a_open"], np.reshape(loop["b"], (n, 1)), np.reshape(loop["k"], (1, n)), np.zeros((1, 1)),
                   ["gimbal_command_rad"], ["autopilot_command_rad"], _states(loop))
