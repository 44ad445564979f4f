"""SC with λ held at 0 is DDPG: its cost critic trains but does not reach the actor, and the two agents draw the
same random numbers, so their runs agree step for step (docs/results.md, stage 21's λ = 0 check)."""

import json

from conftest import SMALL_RUN, run_usc


def rows_without_time(run, drop):
    """progress.csv without the wall-clock columns and the given ones (λ's)."""
    lines = (run / "progress.csv").read_text().splitlines()
    head = lines[0].split(",")
    keep = [i for i, h in enumerate(head) if not h.startswith("Time") and h not in drop]
    return [[l.split(",")[i] for i in keep] for l in lines]


def test_sc_at_lambda_zero_repeats_ddpg_and_a_small_lambda_does_not(tmp_path):
    common = ["--env", "CarGoal2", "--steps", 400, "--seed", 4, *SMALL_RUN]
    run_usc("train", "--agent", "ddpg", "--out", tmp_path / "ddpg", *common)
    zero = ["--set", "agent.lambda.mode=ascent", "--set", "agent.lambda.init=0", "--set", "agent.lambda.lr=0"]
    run_usc("train", "--agent", "sc", "--out", tmp_path / "sc0", *common, *zero)
    small = ["--set", "agent.lambda.mode=ascent", "--set", "agent.lambda.init=0.05", "--set", "agent.lambda.lr=0"]
    run_usc("train", "--agent", "sc", "--out", tmp_path / "sc05", *common, *small)
    drop = {"Train/Lambda"}
    ddpg = rows_without_time(tmp_path / "ddpg", drop)
    assert len(ddpg) > 3   # a header and several log rows
    assert rows_without_time(tmp_path / "sc0", drop) == ddpg
    assert rows_without_time(tmp_path / "sc05", drop) != ddpg   # λ Q_C reaches the actor: the test can fail
    ev = [json.loads(run_usc("eval", "--run", tmp_path / d, "--episodes", 1, "--json").stdout.splitlines()[-1])
          for d in ("ddpg", "sc0")]
    assert ev[0]["return_mean"] == ev[1]["return_mean"] and ev[0]["cost_mean"] == ev[1]["cost_mean"]
