# Fixtures of the Python module's tests: the module (from build/python, PYTHONPATH set by ctest),
# the offroad command the results are compared with, and the source tree's shipped files.
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("OFFROAD_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
OFFROAD = os.environ.get("OFFROAD_BINARY", str(SOURCE_DIR / "build" / "bin" / "offroad"))


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


def run_cli(*args, cwd=None):
    """Runs the offroad command; returns its CompletedProcess (text), failing the test on a non-zero status."""
    done = subprocess.run([OFFROAD, *map(str, args)], capture_output=True, text=True, cwd=cwd)
    assert done.returncode == 0, f"offroad {' '.join(map(str, args))}: status {done.returncode}\n{done.stderr}"
    return done


@pytest.fixture(scope="session")
def cli():
    return run_cli


def g9(v):
    """A value as the CSV files print it: %.9g, and an empty cell for an undefined (NaN) one."""
    return "" if v != v else "%.9g" % v
