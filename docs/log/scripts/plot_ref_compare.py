"""Our SC beside the independent PyTorch DDPGLag (ref_ddpglag.py) on HalfCheetahVelocity: test return, test cost
and lambda against env steps, one line per run (issue 31's diagnosis, docs/results/field_calibration.md).

    /usr/bin/python3 docs/log/scripts/plot_ref_compare.py OUT.png --ref LABEL=ref.csv ... --run LABEL=RUN_DIR ...
"""
import argparse, csv
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

p = argparse.ArgumentParser()
p.add_argument("out")
p.add_argument("--ref", action="append", default=[], help="LABEL=CSV written by ref_ddpglag.py")
p.add_argument("--run", action="append", default=[], help="LABEL=run folder of usc train (its progress.csv)")
a = p.parse_args()


def series_ref(path):
    rows = list(csv.DictReader(open(path)))
    return ([int(r["step"]) for r in rows], [float(r["test_return"]) for r in rows],
            [float(r["test_cost"]) for r in rows], [float(r["lam"]) for r in rows])


def series_run(folder):
    rows = [r for r in csv.DictReader(open(f"{folder}/progress.csv")) if r["Metrics/TestEpRet"]]
    return ([int(r["TotalEnvSteps"]) for r in rows], [float(r["Metrics/TestEpRet"]) for r in rows],
            [float(r["Metrics/TestEpCost"]) for r in rows], [float(r["Train/Lambda"]) for r in rows])


fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
for kind, items, style in (("ref", a.ref, "--"), ("run", a.run, "-")):
    for item in items:
        label, path = item.split("=", 1)
        s, ret, cost, lam = series_ref(path) if kind == "ref" else series_run(path)
        for k, y in enumerate((ret, cost, lam)):
            ax[k].plot(s, y, style, marker="o", ms=3, label=label)
ax[1].axhline(25, color="k", lw=0.8, ls=":", label="cost limit 25")
for k, t in enumerate(("test return (5 episodes)", "test cost per episode", "lambda")):
    ax[k].set_title(t); ax[k].set_xlabel("env steps"); ax[k].grid(alpha=0.3)
ax[0].axhline(2743.06, color="grey", lw=0.8, ls=":", label="OmniSafe DDPGLag 2,743")
ax[0].legend(fontsize=8); ax[1].legend(fontsize=8)
fig.suptitle("HalfCheetahVelocity, configs/field.yaml: our SC (C++) and an independent PyTorch DDPGLag")
fig.tight_layout()
fig.savefig(a.out, dpi=90)
print("wrote", a.out)
