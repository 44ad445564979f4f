"""docs/log/scripts/cost_parts.py: the per-part cost table of a sweep, on a hand-made sweep folder (no training)."""

import json

from sweep_scripts import run_script


def make_item(sweep, index, item_id, env, label, seed, rows):
    run = sweep / "runs" / item_id / "run"
    run.mkdir(parents=True)
    keys = list(rows[0])
    lines = [",".join(keys)] + [",".join(str(r[k]) for k in keys) for r in rows]
    (run / "eval.csv").write_text("\n".join(lines) + "\n")
    return {"index": index, "id": item_id, "env": env, "agent": label, "label": label, "seed": seed}


def test_means_over_episodes_then_seeds_and_missing_parts(tmp_path):
    sweep = tmp_path / "sw"
    ep = lambda cost, goals, **parts: {"episode": 0, "seed": 1, "return": 0.5, "cost": cost, "length": 1000,
                                       "goals": goals, **{"cost_" + k: v for k, v in parts.items()}}
    items = [
        # seed 0: episode means cost 30, buttons 20; seed 1: cost 10, buttons 0 -> row means 20 and 10
        make_item(sweep, 0, "a0", "CarButton1", "sc", 0, [ep(20, 1, buttons=10, hazards=1.5),
                                                          ep(40, 3, buttons=30, hazards=0.5)]),
        make_item(sweep, 1, "a1", "CarButton1", "sc", 1, [ep(10, 2, buttons=0, hazards=0.0)]),
        make_item(sweep, 2, "b0", "CarGoal1", "ddpg", 0, [ep(7, 4, hazards=0.3)]),
    ]
    items.append({"index": 3, "id": "pending", "env": "CarGoal1", "agent": "usc", "label": "usc", "seed": 0})
    (sweep / "manifest.json").write_text(json.dumps({"name": "t", "items": items}))
    out = tmp_path / "parts.md"
    r = run_script("cost_parts", sweep, "--out", out)
    assert r.returncode == 0, r.stderr
    assert out.read_text() == r.stdout
    lines = r.stdout.splitlines()
    assert lines[0] == "| env | row | seeds | goals | cost | cost_buttons | cost_hazards |"
    assert lines[2] == "| CarButton1 | sc | 2 | 2.0 | 20.0 | 10.0 | 0.5 |"
    assert lines[3] == "| CarGoal1 | ddpg | 1 | 4.0 | 7.0 | – | 0.3 |"   # no buttons on a Goal level
    assert len(lines) == 4, "the item without eval.csv is not a row"


def test_a_sweep_without_evaluations_is_one_clear_error(tmp_path):
    sweep = tmp_path / "sw"
    sweep.mkdir()
    (sweep / "manifest.json").write_text(json.dumps({"name": "t", "items": [
        {"index": 0, "id": "x", "env": "CarGoal1", "agent": "sc", "label": "sc", "seed": 0}]}))
    r = run_script("cost_parts", sweep)
    assert r.returncode != 0
    assert "no item has an eval.csv yet" in r.stderr
