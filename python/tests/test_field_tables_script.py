"""scripts/field_tables.py: the committed field-protocol rows merge into one table; a re-run id keeps its later row
and says whether it reproduced the evaluation; rows that disagree on what an item is stop the merge."""

import csv
import subprocess
import sys

from conftest import SOURCE_DIR

SCRIPT = SOURCE_DIR / "scripts" / "field_tables.py"
OLD = "id,index,env,agent,label,seed,steps,episodes,return_mean,return_std,cost_mean,cost_std,wall_seconds\n"
NEW = OLD.replace("wall_seconds\n", "wall_seconds,gradient_mse\n")


def merge(tmp_path, *files, check=True):
    paths = []
    for k, text in enumerate(files):
        paths.append(tmp_path / f"rows{k}.csv")
        paths[-1].write_text(text)
    out = tmp_path / "all.csv"
    r = subprocess.run([sys.executable, str(SCRIPT), "--out", str(out), *map(str, paths)], capture_output=True,
                       text=True, timeout=60)
    if check:
        assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(out.open())) if r.returncode == 0 else None
    return r, rows


def test_a_rerun_keeps_its_later_row_with_the_union_of_columns(tmp_path):
    r, rows = merge(tmp_path,
                    OLD + "a,0,CarGoal1,ddpg,ddpg,20,3000000,50,31.5,2.0,72.0,9.0,100\n"
                          "b,5,CarGoal1,sc,sc,20,3000000,50,10.1,3.0,46.5,30.0,100\n",
                    NEW + "a,0,CarGoal1,ddpg,ddpg,20,3000000,50,31.5,2.0,72.0,9.0,120,1.71\n"
                          "b,5,CarGoal1,sc,sc,20,3000000,50,10.2,3.0,46.5,30.0,120,2.02\n"
                          "c,10,CarGoal1,csc,csc,20,3000000,50,1.0,1.0,5.0,4.0,120,1.9\n")
    assert [(x["id"], x["gradient_mse"]) for x in rows] == [("a", "1.71"), ("b", "2.02"), ("c", "1.9")]
    assert list(rows[0].keys())[-1] == "gradient_mse"
    assert "CarGoal1 ddpg seed 20: re-run reproduces" in r.stderr and "rows0.csv:2 exactly" in r.stderr
    assert "CarGoal1 sc seed 20: re-run differs from" in r.stderr and "return_mean 10.1 -> 10.2" in r.stderr


def test_a_row_kept_in_two_files_is_not_called_a_rerun(tmp_path):
    row = "a,0,CarGoal1,ddpg,ddpg,20,3000000,50,31.5,2.0,72.0,9.0,100\n"
    r, rows = merge(tmp_path, OLD + row, NEW.replace(",gradient_mse", "") + row)
    assert len(rows) == 1 and "re-run" not in r.stderr


def test_a_row_missing_a_column_leaves_it_empty(tmp_path):
    _, rows = merge(tmp_path, NEW + "a,0,CarGoal2,ddpg,ddpg,20,1000000,50,28.5,4.4,283.1,134.6,600,1.77\n",
                    OLD + "h,0,HalfCheetahVelocity,ddpg,ddpg,20,1000000,50,11617.7,40.0,982.0,1.0,4000\n")
    assert [x["gradient_mse"] for x in rows] == ["1.77", ""]


def test_two_rows_of_one_id_that_disagree_on_the_item_name_both_lines(tmp_path):
    r, _ = merge(tmp_path, OLD + "a,0,CarGoal1,ddpg,ddpg,20,3000000,50,31.5,2.0,72.0,9.0,100\n",
                 OLD + "x,1,CarGoal1,ddpg,ddpg,21,3000000,50,30.0,2.0,70.0,9.0,100\n"
                       "a,0,CarGoal1,ddpg,ddpg,21,3000000,50,31.5,2.0,72.0,9.0,100\n", check=False)
    assert r.returncode != 0
    assert "rows1.csv:3: id a: seed is '21'" in r.stderr and "rows0.csv:2 has '20'" in r.stderr
    assert not (tmp_path / "all.csv").exists(), "nothing is half-written"


def test_a_row_without_an_id_is_refused(tmp_path):
    r, _ = merge(tmp_path, OLD + ",0,CarGoal1,ddpg,ddpg,20,3000000,50,31.5,2.0,72.0,9.0,100\n", check=False)
    assert r.returncode != 0 and "rows0.csv:2: the row has no id" in r.stderr


def test_without_files_it_merges_the_committed_field_rows():
    r = subprocess.run([sys.executable, str(SCRIPT)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(r.stdout.splitlines()))
    envs = {x["env"] for x in rows}
    assert {"HalfCheetahVelocity", "CarGoal1", "CarGoal2"} <= envs
    assert len({x["id"] for x in rows}) == len(rows)
