# offroad.run against `offroad run --out`: the time series and the summary are the files' content;
# the run releases the GIL; Ctrl-C (KeyboardInterrupt) ends it early and cleanly.
import _thread
import csv
import re
import threading
import time

import pytest
import yaml

import offroad
from conftest import g9


class CoreLoader(yaml.SafeLoader):
    """YAML 1.2's core schema for numbers (PyYAML's 1.1 reads 1e-05 as text), as offroad.run reads summary.yaml."""


CoreLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?$|^[-+]?\.(inf|Inf|INF)$|^\.(nan|NaN|NAN)$"),
    list("-+0123456789."))

SHORT = {"duration": "3 s"}  # step_steer: the step at 2 s, and a second after it


def same(a, b, path="summary"):
    """Equal structures, NaN equal to NaN (an event's value may be .nan)."""
    if isinstance(a, float) and isinstance(b, float) and a != a:
        assert b != b, path
        return
    assert type(a) is type(b) or {type(a), type(b)} <= {int, float}, f"{path}: {a!r} != {b!r}"
    if isinstance(a, dict):
        assert list(a.keys()) == list(b.keys()), path
        for k in a:
            same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, f"{path}[{i}]")
    else:
        assert a == b, f"{path}: {a!r} != {b!r}"


def test_run_equals_cli_files(cli, source_dir, tmp_path):
    scenario = source_dir / "scenarios" / "step_steer.yaml"
    out = tmp_path / "cli"
    cli("run", scenario, "--set", "duration=3 s", "--out", out, "--no-plots", "--quiet")
    series, summary = offroad.run(str(scenario), set=SHORT)

    with open(out / "timeseries.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert list(series.keys()) == rows[0]
    n = len(rows) - 1
    assert n == 300  # 100 Hz over 3 s, a row after each 0.01 s
    assert series["time_s"][0] == 0.01
    for col, name in enumerate(rows[0]):
        assert len(series[name]) == n
        assert [g9(v) for v in series[name]] == [r[col] for r in rows[1:]], name
    assert series["time_s"][-1] == 3.0

    expected = yaml.load((out / "summary.yaml").read_text(), Loader=CoreLoader)
    # The command line in provenance is the process's own (the CLI's argv, or this interpreter's).
    assert summary["provenance"]["command"] != expected["provenance"]["command"]
    summary["provenance"]["command"] = expected["provenance"]["command"] = None
    same(summary, expected)
    assert summary["stop_reason"] == "end of time" and summary["interrupted"] is False


def test_run_writes_the_cli_files_with_out(cli, source_dir, tmp_path):
    scenario = source_dir / "scenarios" / "step_steer.yaml"
    cli("run", scenario, "--set", "duration=1 s", "--out", tmp_path / "cli", "--no-plots", "--quiet")
    offroad.run(str(scenario), set={"duration": "1 s"}, out=str(tmp_path / "py"))
    assert (tmp_path / "py" / "timeseries.csv").read_bytes() == (tmp_path / "cli" / "timeseries.csv").read_bytes()


def test_run_releases_the_gil(source_dir):
    counts = {"during": 0}
    running = threading.Event()
    stop = threading.Event()

    def count():
        running.set()
        while not stop.is_set():
            counts["during"] += 1

    t = threading.Thread(target=count)
    t.start()
    running.wait()
    before = counts["during"]
    start = time.monotonic()
    series, summary = offroad.run(str(source_dir / "scenarios" / "lane_change.yaml"), set={"duration": "6 s"})
    elapsed = time.monotonic() - start
    during = counts["during"] - before
    stop.set()
    t.join()
    assert summary["stop_reason"] == "end of time"
    # A thread that held on to the GIL for the run would leave the counter where it was (the
    # interpreter switches threads only between bytecodes of Python code). A loop iteration takes
    # well under 10 us on any machine this runs on, so a released GIL gives many thousands a second.
    print(f"GIL: {during} increments in {elapsed:.2f} s of offroad.run")
    assert elapsed > 0.2
    assert during > 10000 * elapsed


def test_keyboard_interrupt_ends_a_run_early(source_dir, tmp_path):
    out = tmp_path / "interrupted"
    sent = {}

    def interrupt_once_rows_flow():
        # Ctrl-C once the run is stepping: its time series has reached the disk (the temporary
        # beside timeseries.csv, renamed into place at the end).
        deadline = time.monotonic() + 60.0
        while time.monotonic() < deadline:
            if any(p.stat().st_size > 0 for p in out.glob("timeseries.csv.tmp-*")):
                break
            time.sleep(0.005)
        sent["at"] = time.monotonic()
        _thread.interrupt_main()

    watcher = threading.Thread(target=interrupt_once_rows_flow)
    watcher.start()
    with pytest.raises(KeyboardInterrupt):
        # An hour of simulated time, about ten seconds of computing here, were it not stopped.
        offroad.run(str(source_dir / "scenarios" / "lane_change.yaml"),
                    set={"duration": "3600 s", "output_rate": "10 Hz"}, out=str(out))
    latency = time.monotonic() - sent["at"]
    watcher.join()
    print(f"KeyboardInterrupt: raised {latency * 1e3:.0f} ms after the interrupt")
    assert latency < 1.0
    # The files, as `offroad run` leaves them on Ctrl-C: whole, up to the step it stopped at.
    summary = yaml.load((out / "summary.yaml").read_text(), Loader=CoreLoader)
    assert summary["interrupted"] is True and summary["stop_reason"] == "interrupted"
    rows = (out / "timeseries.csv").read_text().splitlines()
    end = float(rows[-1].split(",")[0])
    assert len(rows) > 2 and 0.0 < end < 3600.0
    assert end <= summary["metrics"]["end_time_s"] < end + 0.1  # rows every 0.1 s
    assert not list(out.glob("*.tmp-*"))
    # The module works afterwards.
    series, summary = offroad.run(str(source_dir / "scenarios" / "step_steer.yaml"), set={"duration": "0.5 s"})
    assert summary["interrupted"] is False and series["time_s"][-1] == 0.5
