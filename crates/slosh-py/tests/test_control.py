"""Transfer functions, state spaces and the closed loop: python-control objects built from the library's matrices,
their poles those of `slosh stability` and `slosh tf`."""

import json

import numpy as np
import pytest

import slosh
import slosh.control as sc

control = pytest.importorskip("control")


@pytest.fixture(scope="module")
def stability_json(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("stability")
    code, _, err = cli("stability", "--preset", "voyager-1973", "--modes", "1", "--step", "10s", "--out", str(out))
    assert code == 0, err
    with open(out / "stability.json") as f:
        return json.load(f)


@pytest.fixture(scope="module")
def stability():
    return slosh.fly("voyager-1973", n_modes=1, step_s=10.0).stability()


def test_points_equal_stability_json(stability, stability_json):
    assert stability.points() == stability_json["points"]
    assert stability.skipped() == stability_json["skipped"]
    table = stability.table()
    assert list(table["t_s"]) == [p["t_s"] for p in stability_json["points"]]
    assert list(table["stable"]) == [p["stable"] for p in stability_json["points"]]


def test_closed_loop_poles_are_slosh_stability_poles(stability, stability_json):
    """numpy's LAPACK eigenvalues of the same A + B K against the library's Schur eigenvalues: equal to 1e-9 of the
    largest |pole| (two eigen-solvers on one matrix agree to round-off times its condition, far inside this)."""
    points = stability_json["points"]
    for index in range(0, len(points), max(1, len(points) // 12)):
        expected = np.array([p["re"] + 1j * p["im"] for p in points[index]["poles"]])
        poles = np.asarray(sc.closed_loop(stability, index).poles())
        assert isinstance(sc.closed_loop(stability, index), control.StateSpace)
        scale = np.abs(expected).max()
        assert len(poles) == len(expected)
        for p in expected:  # each library pole has a numpy pole at round-off distance
            assert np.abs(poles - p).min() <= 1e-9 * scale, (index, p)
        assert list(map(tuple, stability.poles(index))) == [(p.real, p.imag) for p in expected]


def test_loop_gain_margins_exist(stability, stability_json):
    """The loop broken at the actuator input is the open loop of the margins: its gain at the reported phase
    crossover is the reported gain margin (python-control's frequency response of the library's matrices)."""
    for index, point in enumerate(stability_json["points"][:5]):
        margin = point["min_gain_margin_db"]
        if margin is None:
            continue
        loop = sc.loop_gain(stability, index)
        response = loop(1j * margin["omega_rad_s"])
        gain_db = -20 * np.log10(np.abs(np.squeeze(response)))
        assert abs(gain_db - margin["margin"]) < 1e-6 * max(1.0, abs(margin["margin"])), (index, gain_db)


def test_tank_state_space_and_tf_are_slosh_tf(cli_json):
    args = ["tf", "--radius", "0.6477m", "--depth", "0.8458m", "--accel", "0.5374m/s2", "--density", "1449kg/m3",
            "--surface-tension", "0.02N/m", "--zeta", "0.01", "--json"]
    cli = cli_json(*args)
    model = slosh.cylinder_model(0.6477, 0.8458, 0.5374, 1449.0)
    for reaction in ("force", "moment"):
        tf = cli[reaction]
        assert model.transfer_function(reaction, tf["excitation"], 0.01) == tf
    ss = model.state_space(0.01)
    assert ss["damping_ratios"] == [0.01] * 3 and np.shape(ss["a"]) == (6, 6)
    system = sc.state_space(model, 0.01)
    assert isinstance(system, control.StateSpace)
    tf = sc.transfer_function(model, "force", "acceleration", 0.01)
    assert isinstance(tf, control.TransferFunction)
    library = model.transfer_function("force", "acceleration", 0.01)
    assert np.allclose(sorted(np.asarray(tf.poles()), key=lambda z: (z.imag, z.real)),
                       sorted([complex(*p) for p in library["poles"]], key=lambda z: (z.imag, z.real)), rtol=1e-9)
