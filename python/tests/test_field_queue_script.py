"""scripts/field_queue.sh: its two lanes together run every item of the field-protocol grids exactly once, apart
from the HalfCheetahVelocity calibration items that landed before the queue existed (their rows are committed)."""

import json
import subprocess
from collections import Counter

from conftest import SOURCE_DIR, run_usc

FOLDERS = {"field_hc": "field_table1_halfcheetah", "field_cg1": "field_table1_cargoal1",
           "field_t1_cg2": "field_table1_cargoal2", "field_t1_rest": "field_table1_rest",
           "field_width": "field_width_check"}
LANDED = {("field_hc", 0), ("field_hc", 5), ("field_hc", 6)}   # DDPG seed 20, SC seeds 20-21 (2026-12-24)


def lane(name):
    r = subprocess.run(["bash", str(SOURCE_DIR / "scripts" / "field_queue.sh"), "PIN", "SWEEPS", name, "--dry-run"],
                       capture_output=True, text=True, timeout=60)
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
    expected = planned_items(tmp_path) - LANDED
    assert set(counts) - planned_items(tmp_path) == set(), "an index beyond its grid"
    assert sorted(expected - set(counts)) == [], "items no lane runs"
    assert set(counts) & LANDED == set(), "a landed calibration item is queued again"


def test_the_calibration_comes_first_on_both_lanes():
    a, b = lane("a"), lane("b")
    assert a[:4] == [("field_hc", i) for i in (1, 2, 3, 4)]
    assert b[:3] == [("field_hc", i) for i in (7, 8, 9)]


def test_a_wrong_lane_is_refused():
    r = subprocess.run(["bash", str(SOURCE_DIR / "scripts" / "field_queue.sh"), "PIN", "SWEEPS", "c", "--dry-run"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "lane is a or b" in r.stdout
