"""scripts/extend_sweep.py: a longer sweep's runs continue a shorter one's, and end where fresh runs of the longer
budget end."""

import json

from conftest import run_usc
from sweep_scripts import run_script


def grid(tmp_path, steps, label):
    """Two items (CarGoal1, seeds 0 and 1) of tiny networks; the variant's label names the budget, as real grids do."""
    path = tmp_path / f"grid_{steps}.yaml"
    path.write_text(
        f"name: tiny\nenvs: [CarGoal1]\nagents: []\nseeds: [0, 1]\nsteps: {steps}\n"
        "set:\n  agent.actor_hidden: [8, 8]\n  agent.critic_hidden: [8, 8]\n  agent.batch: 16\n"
        "  agent.warmup_steps: 40\n  agent.update_after: 40\n  train.max_episode_steps: 60\n  train.eval_every: 0\n"
        "  train.log_every: 50\n  train.checkpoint_every: 100\n"
        f"variants:\n  sc-{label}: {{agent: sc, set: {{agent.lambda.lr: 0.01}}}}\n"
        "eval: {episodes: 1}\n")
    return path


def planned(tmp_path, name, steps, label):
    sweep = tmp_path / name
    run_usc("sweep", "plan", grid(tmp_path, steps, label), "--out", sweep)
    return sweep


def hashes(sweep):
    items = json.loads((sweep / "manifest.json").read_text())["items"]
    return [json.loads((sweep / "runs" / it["id"] / "result.json").read_text())["parameter_hash"] for it in items]


def test_extended_runs_end_where_fresh_runs_of_the_longer_budget_end(tmp_path):
    short = planned(tmp_path, "short", 250, "250")
    run_usc("sweep", "run", short)
    fresh = planned(tmp_path, "fresh", 430, "430")
    run_usc("sweep", "run", fresh)
    longer = planned(tmp_path, "longer", 430, "430")
    r = run_script("extend_sweep", short, longer)
    assert r.returncode == 0, r.stderr
    assert "2 run(s) continue" in r.stdout and "250 -> 430 steps" in r.stdout
    items = json.loads((longer / "manifest.json").read_text())["items"]
    item_dir = longer / "runs" / items[0]["id"]
    assert not (item_dir / "run" / "final.json").exists() and not (item_dir / "run" / "agent.bin").exists()
    assert json.loads((item_dir / "extended_from.json").read_text())["steps"] == 250
    run_usc("sweep", "run", longer)
    assert hashes(longer) == hashes(fresh)
    assert hashes(short) != hashes(fresh)   # the extension trained: 250 steps end elsewhere
    sources = json.loads((item_dir / "run" / "config.json").read_text())["sources"]
    assert "resume --steps 430" in sources
    # Run again, every item is begun: nothing is copied over a run.
    r = run_script("extend_sweep", short, longer)
    assert r.returncode == 0 and "already begun" in r.stdout and "0 run(s)" in r.stdout


def test_a_dry_run_copies_nothing_and_a_shorter_budget_is_refused(tmp_path):
    short = planned(tmp_path, "short", 250, "250")
    run_usc("sweep", "run", short)
    longer = planned(tmp_path, "longer", 430, "430")
    r = run_script("extend_sweep", short, longer, "--dry-run")
    assert r.returncode == 0 and "2 run(s) to continue" in r.stdout
    assert not (longer / "runs").exists() or not any((longer / "runs").iterdir())
    r = run_script("extend_sweep", longer, planned(tmp_path, "short2", 250, "250"))   # 430 steps are not cut to 250
    assert r.returncode != 0 and "only lengthens runs" in r.stderr
    r = run_script("extend_sweep", tmp_path / "nowhere", longer)
    assert r.returncode != 0 and "nowhere/manifest.json: no such file" in r.stderr


def test_an_item_without_a_match_starts_fresh(tmp_path):
    short = planned(tmp_path, "short", 250, "250")
    run_usc("sweep", "run", short)
    other = tmp_path / "other.yaml"   # another seed: no item of `short` matches
    other.write_text(grid(tmp_path, 430, "430").read_text().replace("seeds: [0, 1]", "seeds: [7]"))
    sweep = tmp_path / "other"
    run_usc("sweep", "plan", other, "--out", sweep)
    r = run_script("extend_sweep", short, sweep)
    assert r.returncode == 0 and "no matching item" in r.stdout and "0 run(s) continue" in r.stdout
