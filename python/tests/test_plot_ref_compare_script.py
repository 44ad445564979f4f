"""docs/log/scripts/plot_ref_compare.py: our runs' test rounds beside ref_ddpglag.py's rows, in one picture."""

import subprocess
import sys

from sweep_scripts import PROGRESS_HEADER as HEADER, script_path


def inputs(tmp_path):
    ref = tmp_path / "ref.csv"
    ref.write_text("step,test_return,test_cost,saturated,lam,window_cost,cost_mean,cost_std,episodes,wall_s\n"
                   "50000,100.5,900,0.8,0.001,950,0.5,0.5,5,10\n100000,2000,10,0.5,1.2,30,0.5,0.5,5,20\n")
    run = tmp_path / "run"
    run.mkdir()
    # A log row without a test round (blank test columns) is skipped; the two test rows are plotted.
    (run / "progress.csv").write_text("\n".join([
        HEADER, "1000,1,5,3,1000,,,,,,0.001,1,1", "50000,50,7,900,1000,150,880,1000,0,0,0.001,2,1",
        "100000,100,9,20,1000,2500,12,1000,0,0,1.5,3,1"]) + "\n")
    return ref, run


def run(args):
    return subprocess.run([sys.executable, str(script_path("plot_ref_compare"))] + args, capture_output=True, text=True)


def test_writes_one_png_with_both_kinds_of_series(tmp_path):
    ref, folder = inputs(tmp_path)
    out = tmp_path / "cmp.png"
    r = run([str(out), "--ref", f"torch={ref}", "--run", f"ours={folder}"])
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_ref_csv_without_its_columns_fails(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("step,other\n1,2\n")
    r = run([str(tmp_path / "x.png"), "--ref", f"torch={bad}"])
    assert r.returncode != 0 and "test_return" in r.stderr
    assert not (tmp_path / "x.png").exists()
