# SPDX-License-Identifier: BSD-3-Clause
"""nrtrack in Python gives the CLI's numbers: simulate vs `simulate --json`, model vs `model eval`."""
import _thread
import json
import os
import subprocess
import threading

import numpy as np
import pytest

import nrtrack

NRTRACK = os.environ["NRTRACK_BINARY"]


def cli(*args):
    r = subprocess.run([NRTRACK, *args], capture_output=True, text=True, check=False)
    return r


def cli_json(*args):
    r = cli(*args, "--json")
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def printed(v):
    """`v` as the CLI's JSON prints it (ten significant digits)."""
    return float("%.10g" % v)


def test_simulate_gives_the_clis_figures():
    run = nrtrack.simulate(vehicle="quadrotor", trajectory="helix", duration=12, noise=0.001, seed=5,
                           wind=[0.1, 0, 0], plant_step="0.5ms")
    ref = cli_json("simulate", "--vehicle", "quadrotor", "-t", "helix", "--duration", "12",
                   "--noise", "0.001", "--seed", "5", "--wind", "0.1,0,0", "--plant-step", "0.5ms")
    assert run.metrics == ref["metrics"]
    assert run.events == ref["events"]
    for key in ("vehicle", "controller", "trajectory", "duration_s", "period_s", "configs", "energy"):
        assert run.summary[key] == ref[key], key
    assert run.metrics["rmse_position_m"] > 0


def test_sets_take_a_dict_or_a_list():
    by_dict = nrtrack.simulate(duration=4, set={"alpha": [20, 20, 20, 10]})
    by_list = nrtrack.simulate(duration=4, set=["alpha=20,20,20,10"])
    ref = cli_json("simulate", "--duration", "4", "--set", "alpha=20,20,20,10")
    assert by_dict.metrics == by_list.metrics == ref["metrics"]


def test_the_log_is_the_csv_logs_columns(monkeypatch):
    run = nrtrack.simulate(duration=5)
    columns = list(run.log.keys()) if isinstance(run.log, dict) else list(run.log.columns)
    assert columns[0] == "t" and columns[-6:] == ["x_ref", "y_ref", "z_ref", "yaw_ref", "solve_ns", "flags"]
    assert len(run.log["t"]) == run.metrics["rows"]
    # Without pandas: a dict of NumPy arrays.
    monkeypatch.setattr(nrtrack, "_pandas", None)
    plain = nrtrack.simulate(duration=5)
    assert isinstance(plain.log, dict) and isinstance(plain.log["t"], np.ndarray)
    assert plain.log["t"][-1] == pytest.approx(5.0, abs=0.05)
    assert plain.log["solve_ns"].dtype == np.int64


def test_with_pandas_the_log_is_a_dataframe():
    pandas = pytest.importorskip("pandas", reason="python3-pandas absent: the log is a dict of arrays")
    run = nrtrack.simulate(duration=5)
    assert isinstance(run.log, pandas.DataFrame)
    assert run.log.shape[0] == run.metrics["rows"]


def test_model_is_model_eval():
    x = [0.3, -0.2, 0.1, 0.05, -0.02, 0.01, 0.4, -0.3, 1.2, 0.1, 0.2, -0.1]
    u = [0.01, -0.005, 0.002, 0.0003]
    m = nrtrack.model("blimp")
    ref = cli_json("model", "eval", "--vehicle", "blimp", "--x", ",".join(map(str, x)),
                   "--u", ",".join(map(str, u)))
    a, b = m.jacobians(x, u)
    assert [printed(v) for v in m.f(x, u)] == ref["xdot"]
    assert [[printed(v) for v in row] for row in a] == ref["dfdx"]
    assert [[printed(v) for v in row] for row in b] == ref["dfdu"]
    assert a.shape == (m.nx, m.nx) and b.shape == (m.nx, m.nu)


def test_bad_input_is_a_valueerror_with_the_clis_message():
    r = cli("simulate", "--noise", "0.1,0.2")
    assert r.returncode == 2
    with pytest.raises(ValueError) as e:
        nrtrack.simulate(noise=[0.1, 0.2])
    assert "error: " + str(e.value) == r.stderr.strip()
    with pytest.raises(ValueError, match="not a simulate option") as e:
        nrtrack.simulate(nosie=0.1)
    assert e.value.key == "nosie"
    with pytest.raises(ValueError, match="key 'plant-step'") as e:
        nrtrack.simulate(plant_step="fast")
    assert e.value.key == "plant-step"
    with pytest.raises(ValueError, match="unknown"):
        nrtrack.model("no_such_vehicle")


def test_plugins_lists_the_search_path():
    found = {p["name"]: p["kind"] for p in nrtrack.plugins()}
    assert found["blimp"] == "vehicle" and found["nr"] == "controller"


def test_ctrl_c_stops_a_run():
    timer = threading.Timer(0.2, _thread.interrupt_main)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            nrtrack.simulate(duration=3000)
    finally:
        timer.cancel()
