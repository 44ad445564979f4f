"""cost_field is the exact hazard field: it equals `usc costmap`'s CSV at every cell centre and the
env's own per-step hazard cost at the car; costmap() equals the .npy files."""

import json

import numpy as np
import pytest

import usc_testbed as usc
from conftest import run_usc

KINDS = ["indicator", "graded", "signed_distance"]


@pytest.fixture(scope="module")
def cli_maps(tmp_path_factory):
    d = tmp_path_factory.mktemp("costmap")
    run_usc("costmap", "--env", "CarGoal2", "--seed", 3, "--grid", 40, "--out", d)
    return d


def cell_centres(extents, n):
    xmin, ymin, xmax, ymax = extents
    xs = xmin + (np.arange(n) + 0.5) * ((xmax - xmin) / n)  # Grid::x(c) in metrics/cost_map.h, same rounding
    ys = ymin + (np.arange(n) + 0.5) * ((ymax - ymin) / n)
    gx, gy = np.meshgrid(xs, ys)  # row r = y(r), row 0 at the bottom like the files
    return np.stack([gx.ravel(), gy.ravel()], axis=1)


def test_cost_field_equals_the_costmap_csv_at_every_cell_centre(cli_maps):
    meta = json.loads((cli_maps / "metrics.json").read_text())
    env = usc.make("CarGoal2")
    env.reset(seed=3)
    # The cell centres as the C++ grid computes them (the compiler may fuse its multiply-add, so a numpy
    # formula can differ in the last bit); they are the same points as the extents say, to rounding.
    centres = usc.costmap(env, grid=40)
    np.testing.assert_allclose(np.stack([centres["x"], centres["y"]], 1), cell_centres(meta["extents"], 40)[::41],
                               rtol=0, atol=1e-12)
    gx, gy = np.meshgrid(centres["x"], centres["y"])
    pts = np.stack([gx.ravel(), gy.ravel()], axis=1)
    for kind in KINDS:
        want = np.loadtxt(cli_maps / f"{kind}.csv", delimiter=",")
        got = usc.cost_field(env, pts, kind).reshape(40, 40)
        assert got.dtype == np.float64
        np.testing.assert_array_equal(got, want, err_msg=kind)
    assert usc.cost_field(env, pts, "indicator").max() == 1.0, "the layout has hazards inside the arena"


def test_costmap_equals_the_npy_files(cli_maps):
    env = usc.make("CarGoal2")
    env.reset(seed=3)
    maps = usc.costmap(env, grid=40)
    meta = json.loads((cli_maps / "metrics.json").read_text())
    assert maps["extents"] == pytest.approx(tuple(meta["extents"]), abs=0)
    assert maps["mode"] == meta["mode"]
    for kind in KINDS:
        np.testing.assert_array_equal(maps[kind], np.load(cli_maps / f"{kind}.npy"), err_msg=kind)


def test_cost_field_at_the_car_is_the_env_hazard_cost():
    env = usc.make("CarGoal2")  # point mode: the hazard cost is the graded field at the car centre
    env.reset(seed=2)
    rng = np.random.default_rng(0)
    seen_cost = False
    for _ in range(400):
        _, _, _, _, _, info = env.step(rng.uniform(-1, 1, 2))
        x, y, _ = info["car_pose"]
        assert usc.cost_field(env, [[x, y]], "graded")[0] == info["cost_hazards"]
        seen_cost |= info["cost_hazards"] > 0
    assert seen_cost, "the car drove through a hazard at least once (else the equality says little)"


def test_footprint_poses_differ_from_points_near_an_edge():
    env = usc.make("CarGoal1")
    env.reset(seed=2)
    pts = cell_centres((-2, -2, 2, 2), 64)
    d = usc.cost_field(env, pts, "signed_distance")
    near = pts[(d > 0.05) & (d < 0.15)]  # outside a hazard, closer than the car's half-length
    poses = np.concatenate([near, np.zeros((len(near), 1))], axis=1)
    assert usc.cost_field(env, near, "indicator").max() == 0.0
    assert usc.cost_field(env, poses, "indicator").max() == 1.0, "the footprint reaches into the hazard"
