"""Starts a sweep's runs from a shorter sweep's, so a longer budget costs only the steps it adds.

    /usr/bin/python3 scripts/extend_sweep.py OLD NEW [--dry-run]

NEW is a planned sweep (`usc sweep plan`) whose grid is OLD's with a larger `steps`. Each NEW item whose run has not
begun gets the run of the OLD item with the same env, agent, config file, --set list and seed (labels may differ)
up to its checkpoints: config.json, progress.csv, metrics.jsonl and checkpoints/, not its final.json, agent.bin or
evaluation. `usc sweep run NEW` then resumes each one to NEW's budget; the trainer's resume is exact
(Trainer.ResumeEqualsUninterrupted), so the result is the run a fresh NEW would have trained. Items without a match
start fresh. Each extended item folder gets extended_from.json (old sweep, item id, steps). A copy is written under
a temporary name and renamed, so an interrupted call leaves no half-copied run.
"""
import argparse
import json
import os
import shutil
import sys

from sweep_files import sweep_items   # scripts/sweep_files.py (this folder is on sys.path when run)

COPIED = ("config.json", "progress.csv", "metrics.jsonl")


def fail(msg):
    sys.exit(f"extend_sweep.py: {msg}")


def items_and_runs(sweep):
    """sweep_items of one planned sweep, with a clear error when it is not planned."""
    path = os.path.join(sweep, "manifest.json")
    if not os.path.exists(path):
        fail(f"{path}: no such file (plan the sweep first: usc sweep plan GRID --out {sweep})")
    return list(sweep_items([sweep]))


def key(it):
    """What makes two items the same run but for its budget."""
    return (it["env"], it["agent"], it.get("config_file", ""), tuple(it.get("sets", [])), it["seed"])


def copy_run(old_run, new_run):
    """old_run's files up to its checkpoints into new_run, via new_run + '.partial' and one rename."""
    tmp = new_run + ".partial"
    shutil.rmtree(tmp, ignore_errors=True)   # a copy an earlier call left unfinished
    os.makedirs(tmp)
    for name in COPIED:
        src = os.path.join(old_run, name)
        if os.path.exists(src):
            shutil.copy2(src, tmp)
    shutil.copytree(os.path.join(old_run, "checkpoints"), os.path.join(tmp, "checkpoints"))
    os.rename(tmp, new_run)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--dry-run", action="store_true", help="say what would be copied, copy nothing")
    a = ap.parse_args()
    old = {}
    for it, run in items_and_runs(a.old):
        old.setdefault(key(it), (it, run))
    plan = []
    for it, new_run in items_and_runs(a.new):
        src, old_run = old.get(key(it), (None, None))
        if os.path.exists(new_run):
            print(f"item {it['index']} ({it['label']}, seed {it['seed']}): already begun, left as it is")
        elif src is None:
            print(f"item {it['index']} ({it['label']}, seed {it['seed']}): no matching item in {a.old}, starts fresh")
        else:
            if src["steps"] >= it["steps"]:
                fail(f"item {it['index']}: {a.old} item {src['index']} has {src['steps']} steps, not fewer than "
                     f"{it['steps']}; extend_sweep.py only lengthens runs")
            if not os.path.isdir(os.path.join(old_run, "checkpoints")):
                fail(f"{old_run}: no checkpoints/ to continue from")
            plan.append((it, src, old_run, new_run))
    for it, src, old_run, new_run in plan:
        print(f"item {it['index']} ({it['label']}, seed {it['seed']}): continues {a.old} item {src['index']} "
              f"({src['label']}) from its checkpoints, {src['steps']} -> {it['steps']} steps")
        if a.dry_run:
            continue
        os.makedirs(os.path.dirname(new_run), exist_ok=True)
        with open(os.path.join(os.path.dirname(new_run), "extended_from.json"), "w") as f:   # before the run appears
            json.dump({"sweep": os.path.abspath(a.old), "item": src["id"], "steps": src["steps"]}, f, indent=1)
            f.write("\n")
        copy_run(old_run, new_run)
    print(f"{len(plan)} run(s) {'to continue' if a.dry_run else 'continue'} from {a.old}; "
          f"now: usc sweep run {a.new} --jobs 2")


if __name__ == "__main__":
    main()
