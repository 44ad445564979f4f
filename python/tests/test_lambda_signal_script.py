"""docs/log/scripts/lambda_signal.py: what a constrained run's λ saw (training episodes) against its test rounds, per window."""

import json

from sweep_scripts import PROGRESS_HEADER as HEADER, empty_sweep, load_script, run_script


def row(step, cost, test_cost="", lam=0.0):
    test = f"1,{test_cost},1000,0,0" if test_cost != "" else ",,,,"
    return f"{step},{step // 10},0.5,{cost},10,{test},{lam},1,1"


def sweep_of(tmp_path, agents):
    """A sweep whose items (one per agent) share a hand-made progress.csv over 60 steps, chi = 25."""
    sweep = tmp_path / "sw"
    items = []
    for k, agent in enumerate(agents):
        run = sweep / "runs" / f"i{k}" / "run"
        run.mkdir(parents=True)
        lines = [HEADER, row(10, 100), row(20, 0, 30), row(30, 2), row(40, 90, 10), row(50, 0), row(60, 1, 70, 0.25)]
        (run / "progress.csv").write_text("\n".join(lines) + "\n")
        (run / "final.json").write_text(json.dumps({"cost_limit": 25.0}))
        items.append({"index": k, "id": f"i{k}", "env": "CarGoal1", "agent": agent, "label": agent, "seed": 5})
    (sweep / "manifest.json").write_text(json.dumps({"name": "t", "items": items}))
    return sweep


def test_window_means_take_the_rows_of_each_half_open_window():
    mod = load_script("lambda_signal")
    rows = [{"TotalEnvSteps": str(s), "c": c} for s, c in ((10, "4"), (20, "8"), (30, ""), (40, "1"), (50, "3"))]
    assert mod.window_means(rows, "c", 0, 20) == [6.0, 1.0, 3.0]      # (0,20], (20,40] (one blank cell), (40,60]
    assert mod.window_means(rows, "c", 20, 20) == [1.0, 3.0]          # the row at 20 is before the start
    assert mod.window_means(rows, "c", 0, 20, max) == [8.0, 1.0, 3.0]
    assert mod.window_means(rows, "c", 0, 10)[2] is None              # (20,30]: only a blank cell
    assert mod.above([30.0, None, 10.0], 25.0) == "1 / 2"


def test_a_constrained_item_is_one_row_and_ddpg_is_left_out(tmp_path):
    r = run_script("lambda_signal", sweep_of(tmp_path, ["ddpg", "sc"]), "--start", "0", "--width", "30")
    assert r.returncode == 0, r.stderr
    rows = [l for l in r.stdout.splitlines() if l.startswith("| ")][1:]   # after the header
    assert len(rows) == 1
    cells = [c.strip() for c in rows[0].strip("|").split("|")]
    # Windows (0,30], (30,60]: training costs 100, 0, 2 (mean 34, median 2) and 90, 0, 1 (30.3, 1); tests 30 and
    # 10, 70 (40).
    assert cells == ["CarGoal1", "sc", "5", "0.250", "34, 30", "2 / 2", "2, 1", "30, 40", "2 / 2"]


def test_errors_name_the_problem(tmp_path):
    r = run_script("lambda_signal", empty_sweep(tmp_path))
    assert r.returncode != 0 and "no finished constrained item" in r.stderr
    (tmp_path / "b").mkdir()
    r = run_script("lambda_signal", empty_sweep(tmp_path / "b"), "--width", "0")
    assert r.returncode != 0 and "--width must be >= 1" in r.stderr
