"""scripts/keep_runs.py: a finished item's small record is kept so that `usc plot` still draws it without the sweep
folder; progress.csv keeps its test rounds and every 10,000th step; kept items are not rewritten."""

import csv

from conftest import run_usc
from sweep_scripts import evaluated_item_sweep, load_script, run_script


def test_a_kept_record_plots_without_its_sweep_folder(tmp_path, trained_run):
    sweep, run, _ = evaluated_item_sweep(tmp_path, trained_run, 2)
    (sweep / "runs" / "x" / "result.json").write_text('{"id": "x", "label": "sc-kept"}\n')
    dest = tmp_path / "kept"
    r = run_script("keep_runs", sweep, "--dest", dest)
    assert r.returncode == 0, r.stderr
    assert "1 runs kept" in r.stderr
    kept = dest / "x" / "run"
    assert sorted(p.name for p in kept.iterdir()) == ["config.json", "eval.csv", "eval.json", "final.json",
                                                      "progress.csv"]
    assert (kept / "eval.csv").read_text() == (run / "eval.csv").read_text()
    rows = list(csv.DictReader((kept / "progress.csv").open()))
    assert rows and all(x["Metrics/TestEpRet"] != "" for x in rows), "a 200-step run keeps its test rounds only"
    out = run_usc("plot", "--runs", kept, "--out", tmp_path / "p.png")
    assert "1 curve from 1 run (test episodes)" in out.stdout
    again = run_script("keep_runs", sweep, "--dest", dest)
    assert "0 runs kept" in again.stderr and "1 were already there" in again.stderr


def test_progress_keeps_test_rounds_and_every_ten_thousandth_step():
    cut = load_script("keep_runs").cut_progress
    text = "TotalEnvSteps,Metrics/EpRet,Metrics/TestEpRet\n" + "".join(
        f"{s},1,{'5' if s % 25_000 == 0 else ''}\n" for s in range(1000, 60_001, 1000))
    steps = [int(line.split(",")[0]) for line in cut(text).splitlines()[1:]]
    assert steps == [10_000, 20_000, 25_000, 30_000, 40_000, 50_000, 60_000]


def test_a_finished_item_missing_a_file_is_refused(tmp_path, trained_run):
    sweep, run, _ = evaluated_item_sweep(tmp_path, trained_run, 1)
    (sweep / "runs" / "x" / "result.json").write_text("{}\n")
    (run / "final.json").unlink()
    r = run_script("keep_runs", sweep, "--dest", tmp_path / "kept")
    assert r.returncode != 0 and "final.json missing from a finished item" in r.stderr
    assert not (tmp_path / "kept" / "x" / "result.json").exists()


def test_a_folder_without_a_manifest_is_refused(tmp_path):
    r = run_script("keep_runs", tmp_path)
    assert r.returncode != 0 and "not a sweep folder (no manifest.json)" in r.stderr
