# offroad.tyre against `offroad tyre --out`: the same grid (load outermost, then slip, then slip
# angle) gives the same table to the last digit, compared as the CSV's text.
import csv
import math
import subprocess

import numpy as np
import pytest

import offroad
from conftest import OFFROAD, g9

# Bare numbers are SI on the command line (N, -, rad), so both sides read the same doubles.
LOADS = "3000,5200"
SLIPS = "-0.5,-0.1,0,0.05,0.2,0.6"
ALPHAS = "0,0.02,0.05,0.1,0.2,0.35,0.6"
SOIL = "lean-clay-32-wes"  # a soft clay: sinkage and compaction resistance of some size


def values(text):
    return np.array([float(t) for t in text.split(",")])


def cli_table(cli, tmp_path, model):
    out = tmp_path / f"{model}.csv"
    cli("tyre", "--model", model, "--soil", SOIL, "--load", LOADS, "--slip", SLIPS, "--alpha", ALPHAS, "--out", out)
    with open(out, newline="") as f:
        return list(csv.reader(f))


@pytest.mark.parametrize("model", ["spoke", "extended"])
def test_tyre_equals_cli_to_the_last_digit(cli, tmp_path, model):
    rows = cli_table(cli, tmp_path, model)
    header, body = rows[0], rows[1:]
    load, slip, alpha = np.meshgrid(values(LOADS), values(SLIPS), values(ALPHAS), indexing="ij")
    t = offroad.tyre(model=model, soil=SOIL, load=load, slip=slip, alpha=alpha)
    assert list(t.keys()) == header + ["status"]
    assert t["model"] == model
    assert t["soil"] == SOIL
    assert t["Fx_N"].shape == (2, 6, 7)
    assert len(body) == 2 * 6 * 7
    assert all(s == "ok" for s in t["status"].ravel())
    flat = {k: np.ravel(v) for k, v in t.items() if k not in ("model", "soil")}
    for i, row in enumerate(body):
        got = [t["model"]] + [g9(flat[c][i]) for c in header[1:-1]] + [t["soil"]]
        assert got == row, f"row {i + 2}"
    # The model defines the forces on this soil (a NaN would print as an empty cell on both sides).
    assert np.isfinite(flat["Fy_N"]).all() and np.isfinite(flat["sinkage_m"]).all()


def test_tyre_broadcasts_and_keeps_units():
    t = offroad.tyre(model="extended", soil=SOIL, load=5200.0, slip=0.1, alpha=np.array([0.0, math.radians(10)]))
    assert t["Fy_N"].shape == (2,)
    np.testing.assert_array_equal(t["load_N"], [5200.0, 5200.0])
    np.testing.assert_array_equal(t["slip_angle_deg"], [0.0, math.radians(10) * 180.0 / math.pi])
    # Fy > 0 for alpha > 0 and none without a slip angle (tyre/tyre_model.h's convention).
    assert t["Fy_N"][0] == 0.0 and t["Fy_N"][1] > 0.0


def test_tyre_overrides_as_the_cli(cli, tmp_path):
    out = tmp_path / "set.csv"
    cli("tyre", "--model", "extended", "--soil", SOIL, "--load", "4000", "--slip", "0.2", "--alpha", "0.1",
        "--set", "soil.cohesion=9 kPa", "--set", "tyre.contact_width=0.2", "--out", out)
    row = list(csv.reader(open(out, newline="")))[1]
    t = offroad.tyre(model="extended", soil=SOIL, load=4000, slip=0.2, alpha=0.1,
                     set={"soil.cohesion": "9 kPa", "tyre.contact_width": 0.2})
    plain = offroad.tyre(model="extended", soil=SOIL, load=4000, slip=0.2, alpha=0.1)
    assert g9(float(t["Fx_N"])) == row[4] and g9(float(t["Fy_N"])) == row[5]
    assert float(t["Fx_N"]) != float(plain["Fx_N"])  # the overrides took effect


def test_status_names_a_solver_failure_as_the_cli_warns(tmp_path):
    # The spoke model on deep snow at 5.2 kN: the carcass does not find its root (the CLI exits 3).
    out = tmp_path / "snow.csv"
    done = subprocess.run([OFFROAD, "tyre", "--model", "spoke", "--soil", "snow-us", "--load", "5200", "--slip", "0.1",
                           "--alpha", "0,0.1", "--out", str(out)], capture_output=True, text=True)
    assert done.returncode == 3, done.stderr
    t = offroad.tyre(model="spoke", soil="snow-us", load=5200.0, slip=0.1, alpha=[0.0, 0.1])
    failed = [i for i, s in enumerate(t["status"]) if s != "ok"]
    assert failed, "the point is expected to fail"
    for i in failed:
        assert t["status"][i] == "root not bracketed"
        assert ("offroad: warning: spoke on soil snow-us: root not bracketed at load 5200 N, slip 0.1, slip angle "
                f"{float(t['slip_angle_deg'][i]):.6g} deg") in done.stderr
    rows = list(csv.reader(open(out, newline="")))[1:]
    for i, row in enumerate(rows):
        assert [g9(t[c][i]) for c in ("Fx_N", "Fy_N", "sinkage_m")] == [row[4], row[5], row[9]]
