# offroad.sweep against `offroad sweep`'s results.csv: every column, every cell.
import csv
import math

import numpy as np

import offroad


def study(tmp_path, source_dir):
    path = tmp_path / "tiny.yaml"
    path.write_text(
        "kind: study\n"
        "name: tiny\n"
        f"scenario: {source_dir / 'scenarios' / 'step_steer.yaml'}\n"
        "set:\n"
        "  duration: 2.5 s\n"
        "grid:\n"
        "  terrain.soil: [concrete-dry, sandy-loam-table-4.1]\n"
        "  initial.speed: [3, 5]\n"              # bare numbers: m/s, a numeric column
        "metrics: [distance_m, peak_yaw_rate_radps, second_half_rear_slip, lift_off_time_s]\n")
    return path


def test_sweep_equals_cli_results(cli, source_dir, tmp_path):
    path = study(tmp_path, source_dir)
    cli("sweep", path, "--jobs", "2", "--out", tmp_path / "out", "--quiet")
    with open(tmp_path / "out" / "results.csv", newline="") as f:
        rows = list(csv.reader(f))
    table = offroad.sweep(str(path), jobs=2)
    header, body = rows[0], rows[1:]
    assert list(table.keys()) == header
    assert len(body) == 4
    assert table["case"].dtype == np.int64 and list(table["case"]) == [1, 2, 3, 4]
    assert table["terrain.soil"] == [r[1] for r in body]  # text: a list
    assert isinstance(table["initial.speed"], np.ndarray)
    assert table["stop_reason"] == [r[3] for r in body]
    for col, name in enumerate(header):
        for i, r in enumerate(body):
            v = table[name][i]
            if isinstance(v, str):
                assert v == r[col], (name, i)
            elif r[col] in ("", "nan"):
                assert math.isnan(v), (name, i)  # a metric a case has none of, or an undefined one
            else:
                assert v == float(r[col]), (name, i)  # the cell's number exactly (it reads back without loss)
    # One thread or two: the same table.
    one = offroad.sweep(str(path), jobs=1)
    for name in header:
        np.testing.assert_array_equal(np.asarray(one[name]), np.asarray(table[name]))
    assert np.isfinite(table["distance_m"]).all() and (table["distance_m"] > 0).all()
    assert any(r[header.index("lift_off_time_s")] == "nan" for r in body)  # the NaN branch was taken


def test_keyboard_interrupt_ends_a_sweep(source_dir, tmp_path):
    import _thread
    import threading
    import time

    import pytest

    # Four lane changes of an hour each: tens of seconds of computing on two threads. Ctrl-C after 2 s.
    path = tmp_path / "long.yaml"
    path.write_text(
        "kind: study\n"
        "name: long\n"
        f"scenario: {source_dir / 'scenarios' / 'lane_change.yaml'}\n"
        "set:\n"
        "  duration: 3600 s\n"
        "grid:\n"
        "  initial.speed: [3, 4, 5, 6]\n"
        "metrics: [distance_m]\n")
    # The set-up a case does before its first step (compiling, its tyre maps), which an interrupt
    # does not cut short: the same cases for 0.01 s.
    short = tmp_path / "short.yaml"
    short.write_text(path.read_text().replace("name: long", "name: short").replace("3600 s", "0.01 s"))
    start = time.monotonic()
    offroad.sweep(str(short), jobs=2)
    setup = time.monotonic() - start
    sent = {}

    def interrupt():
        time.sleep(2.0)
        sent["at"] = time.monotonic()
        _thread.interrupt_main()

    t = threading.Thread(target=interrupt)
    start = time.monotonic()
    t.start()
    with pytest.raises(KeyboardInterrupt):
        offroad.sweep(str(path), jobs=2)
    latency = time.monotonic() - sent["at"]
    t.join()
    print(f"KeyboardInterrupt: the sweep ended {latency * 1e3:.0f} ms after the interrupt, "
          f"{time.monotonic() - start:.1f} s after its start; the cases' set-up takes {setup:.1f} s")
    # At most the set-up of the cases running then (no case starts after the interrupt), and a step.
    assert latency < setup + 1.0
    assert offroad.check(str(path)) == "study 'long', 4 cases"  # the module works afterwards
