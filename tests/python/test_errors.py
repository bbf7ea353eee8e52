# Bad input raises offroad.InputError, a ValueError, with the parts of the command line's one-line
# message: the file, line and column, the key, the value and the rule.
import subprocess

import numpy as np
import pytest

import offroad
from conftest import OFFROAD


def cli_error_line(*args):
    done = subprocess.run([OFFROAD, *map(str, args)], capture_output=True, text=True)
    assert done.returncode == 2, done.stderr
    return done.stderr.strip().splitlines()[-1]


def test_check_raises_input_error_with_its_parts(tmp_path):
    soil = tmp_path / "bad-soil.yaml"
    soil.write_text(
        "kind: soil\n"
        "name: bad\n"
        "friction_angle: 30 deg\n"
        "cohesion:   -4 kPa\n"      # line 4; the value starts at column 13
        "sinkage_exponent: 0.8\n"
        "cohesive_modulus: 10 kN/m^1.8\n"
        "frictional_modulus: 1000 kN/m^2.8\n"
        "shear_deformation_modulus: 1 cm\n")
    with pytest.raises(offroad.InputError) as caught:
        offroad.check(str(soil))
    e = caught.value
    assert isinstance(e, ValueError)
    assert (e.file, e.line, e.column) == (str(soil), 4, 13)
    assert e.key == "cohesion"
    assert e.value == "-4 kPa"
    assert e.rule == "must be >= 0 Pa"
    assert e.where == f"{soil}:4:13"
    # str() is the command line's line.
    assert cli_error_line("check", soil) == str(e)
    assert str(e) == f"{soil}:4:13: error: cohesion = '-4 kPa': must be >= 0 Pa"


def test_check_returns_the_description(source_dir):
    assert offroad.check(str(source_dir / "scenarios" / "soils" / "lete-sand.yaml")) == "soil 'lete-sand'"


def test_run_and_sweep_raise_it_too(source_dir, tmp_path):
    with pytest.raises(offroad.InputError) as caught:
        offroad.run(str(source_dir / "scenarios" / "step_steer.yaml"), set={"duration": "-1 s"})
    e = caught.value
    assert e.where == "--set duration" and e.file is None and e.line is None and e.column is None
    assert e.key == "duration" and e.value == "-1 s"
    with pytest.raises(offroad.InputError) as caught:
        offroad.sweep(str(tmp_path / "missing.yaml"))
    assert caught.value.file == str(tmp_path / "missing.yaml")
    with pytest.raises(offroad.InputError) as caught:
        offroad.sweep(str(source_dir / "scenarios" / "studies" / "stall_map.yaml"), jobs=-1)
    assert (caught.value.where, caught.value.key, caught.value.value) == ("offroad.sweep", "jobs", "-1")
    assert caught.value.rule == "must be in [0, 1024] (0: one a processor core)"


def test_tyre_arguments_raise_it():
    with pytest.raises(offroad.InputError) as caught:
        offroad.tyre(model="nonsense")
    e = caught.value
    assert (e.file, e.key, e.value) == (None, "model", "nonsense")
    assert e.rule.startswith("unknown model (known: ") and "extended" in e.rule and "spoke" in e.rule

    with pytest.raises(offroad.InputError) as caught:
        offroad.tyre(model="extended", slip=np.array([0.1, 1.5]))
    e = caught.value
    assert isinstance(e, ValueError)
    assert (e.key, e.value, e.rule) == ("slip", "1.5", "1.5 must be in [-1, 1] (at flat index 1)")

    with pytest.raises(offroad.InputError) as caught:
        offroad.tyre(model="extended", load=-5.0)
    assert (caught.value.key, caught.value.value) == ("load", "-5")

    with pytest.raises(offroad.InputError) as caught:
        offroad.tyre(model="extended", set={"rim.width": 1})
    assert caught.value.key == "--set" and caught.value.rule == "prefix 'rim' must be tyre or soil"

    with pytest.raises(offroad.InputError) as caught:
        offroad.tyre(model="extended", set={"soil.cohesion": "-3 kPa"})
    assert (caught.value.where, caught.value.value) == ("--set soil.cohesion", "-3 kPa")


def test_unknown_files_are_named_at_the_argument():
    with pytest.raises(offroad.InputError) as caught:
        offroad.tyre(model="spoke", soil="no-such-soil")
    e = caught.value
    assert (e.where, e.file, e.key, e.value) == ("offroad.tyre", None, "soil", "no-such-soil")
    assert e.rule.startswith("unknown soil (known: ") and "lean-clay-32-wes" in e.rule
    with pytest.raises(offroad.InputError) as caught:
        offroad.tyre(model="spoke", tyre="no-such-tyre")
    assert (caught.value.key, caught.value.value) == ("tyre", "no-such-tyre")
