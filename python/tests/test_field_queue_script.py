"""scripts/field_queue.sh: its two lanes together run every item of the field-protocol grids exactly once, and a
lane skips the items whose rows are committed (on field_cg1: committed with their cost maps)."""

import json
import os
import subprocess
from collections import Counter

from conftest import SOURCE_DIR, USC, run_usc

FOLDERS = {"field_hc": "field_table1_halfcheetah", "field_cg1": "field_table1_cargoal1",
           "field_t1_cg2": "field_table1_cargoal2", "field_t1_rest": "field_table1_rest",
           "field_width": "field_width_check"}
QUEUE = SOURCE_DIR / "scripts" / "field_queue.sh"


def lane(name):
    r = subprocess.run(["bash", str(QUEUE), "PIN", "SWEEPS", name, "--dry-run"], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 0, r.stderr
    return [(f, int(i)) for f, i in (line.split() for line in r.stdout.splitlines())]


def planned_items(tmp_path):
    """(folder, index) of every item, planned from the grids with this build."""
    items = set()
    for folder, grid in FOLDERS.items():
        out = tmp_path / folder
        run_usc("sweep", "plan", SOURCE_DIR / "configs" / "grids" / f"{grid}.yaml", "--out", out)
        n = len(json.loads((out / "manifest.json").read_text())["items"])
        items |= {(folder, i) for i in range(n)}
    return items


def test_the_two_lanes_run_every_item_once(tmp_path):
    a, b = lane("a"), lane("b")
    counts = Counter(a + b)
    assert [k for k, c in counts.items() if c > 1] == [], "an item is queued twice"
    planned = planned_items(tmp_path)
    assert set(counts) - planned == set(), "an index beyond its grid"
    assert sorted(planned - set(counts)) == [], "items no lane runs"


def test_the_calibration_comes_first_on_both_lanes():
    assert lane("a")[:5] == [("field_hc", i) for i in range(5)]
    assert lane("b")[:5] == [("field_hc", i) for i in range(5, 10)]


def test_a_wrong_lane_is_refused():
    r = subprocess.run(["bash", str(QUEUE), "PIN", "SWEEPS", "c", "--dry-run"], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 2 and "lane is a, b or short" in r.stdout


def test_the_short_lane_runs_the_1m_car_items_in_their_lanes_order(tmp_path):
    """Lane short is for a sitting's last hours: every 1M-step car item (CarGoal2, CarButton1, CarButton2) in the
    order lanes a and b run them, and nothing else (no 3M item, no MuJoCo task)."""
    short = lane("short")
    planned_items(tmp_path)
    manifests = {f: json.loads((tmp_path / f / "manifest.json").read_text())["items"]
                 for f in ("field_t1_cg2", "field_t1_rest")}
    car_1m = [(f, i) for f, i in lane("a") + lane("b") if f in manifests
              and manifests[f][i]["env"] in ("CarGoal2", "CarButton1", "CarButton2")]
    assert len(car_1m) == 30 + 36 and short == car_1m
    assert all(manifests[f][i]["steps"] == 1_000_000 for f, i in short)


def run_lane_with_stub(tmp_path, kept_rows):
    """Lane b on a stub pin (this build's usc, an order.sh that only records what it is asked to run) with the
    given committed rows file; returns the (folder, index) pairs handed to order.sh and the lane's output."""
    pin, sweeps, kept = tmp_path / "pin", tmp_path / "sweeps", tmp_path / "kept"
    for d in (pin, kept):
        d.mkdir()
    (pin / "usc").symlink_to(USC)
    for d in ("configs", "models"):
        (pin / d).symlink_to(SOURCE_DIR / d)
    (pin / "order.sh").write_text(f'#!/usr/bin/env bash\necho "$(basename "$1") $2" >> {tmp_path}/ran\n')
    (pin / "order.sh").chmod(0o755)
    (kept / "field_rows.csv").write_text(kept_rows(sweeps))
    r = subprocess.run(["bash", str(QUEUE), str(pin), str(sweeps), "b"], capture_output=True, text=True, timeout=240,
                       env={**os.environ, "USC_KEPT_ROWS": str(kept)})
    assert r.returncode == 0, r.stderr
    ran = [(f, int(i)) for f, i in (line.split() for line in (tmp_path / "ran").read_text().splitlines())]
    return ran, r.stdout


def test_a_lane_skips_committed_rows_and_field_cg1_rows_without_maps_run_again(tmp_path):
    header = "id,index,env,agent,label,seed,gradient_mse\n"

    def rows(sweeps):
        # The lane plans the folders before it reads this: plan field_hc and field_cg1 here to learn the ids.
        for folder in ("field_hc", "field_cg1"):
            run_usc("sweep", "plan", SOURCE_DIR / "configs" / "grids" / f"{FOLDERS[folder]}.yaml", "--out",
                    sweeps / folder)
        hc = json.loads((sweeps / "field_hc" / "manifest.json").read_text())["items"]
        cg1 = json.loads((sweeps / "field_cg1" / "manifest.json").read_text())["items"]
        return (header + f"{hc[5]['id']},5,,,,,\n{hc[7]['id']},7,,,,,\n"
                + f"{cg1[0]['id']},0,,,,,\n{cg1[5]['id']},5,,,,,1.25\n{cg1[10]['id']},10,,,,,0.5\n")

    ran, out = run_lane_with_stub(tmp_path, rows)
    expected = [f for f in lane("b") if f not in {("field_hc", 5), ("field_hc", 7), ("field_cg1", 5),
                                                    ("field_cg1", 10)}]
    assert ran == expected
    assert ("field_cg1", 0) in ran, "a field_cg1 row without cost maps does not count as landed"
    assert out.count("its row is committed") == 4
