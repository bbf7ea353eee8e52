# examples/fy_alpha.py runs and writes its CSV (the form it takes without matplotlib): Fy against the
# slip angle for the default model and the extended one, as offroad.tyre gives them.
import csv
import math
import os
import subprocess
import sys

import offroad


def test_fy_alpha_example_writes_its_csv(source_dir, tmp_path):
    done = subprocess.run([sys.executable, str(source_dir / "examples" / "fy_alpha.py"), "--soil", "lean-clay-32-wes",
                           "--csv", "--out", str(tmp_path)], capture_output=True, text=True, env=dict(os.environ))
    assert done.returncode == 0, done.stderr
    rows = list(csv.reader(open(tmp_path / "fy_alpha.csv", newline="")))
    assert rows[0] == ["slip_angle_deg", "spoke_Fy_N", "extended_Fy_N"]
    assert [r[0] for r in rows[1:]] == [str(a) for a in range(31)]
    for col, model in ((1, "spoke"), (2, "extended")):
        t = offroad.tyre(model=model, soil="lean-clay-32-wes", load=5200.0, slip=0.1,
                         alpha=[math.radians(a) for a in range(31)])
        assert [r[col] for r in rows[1:]] == ["%.9g" % v for v in t["Fy_N"]]
    assert rows[1][1:] == ["0", "0"]  # no slip angle, no lateral force
