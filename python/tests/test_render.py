"""render() is `usc scenario render`'s cairo drawing as an H x W x 3 uint8 array, pixel for pixel."""

import numpy as np

import usc_testbed as usc
from conftest import run_usc
from png_decode import read_png


def test_render_shape_and_content():
    env = usc.make("CarGoal2", render_mode="rgb_array", render_size=128)
    env.reset(seed=1)
    frame = env.render()
    assert frame.shape == (128, 128, 3) and frame.dtype == np.uint8
    assert len(np.unique(frame.reshape(-1, 3), axis=0)) > 10, "a picture, not a blank"
    env.step([1.0, -1.0])
    for _ in range(30):
        env.step([1.0, -1.0])
    assert not np.array_equal(frame, env.render()), "the car moved"


def test_render_equals_the_cli_png(tmp_path):
    png = tmp_path / "layout.png"
    run_usc("scenario", "render", "CarButton1", "--seed", 4, "--size", 160, "--title", "T", "--out", png)
    env = usc.make("CarButton1", render_size=160, render_title="T")
    env.reset(seed=4)
    np.testing.assert_array_equal(env.render(), read_png(png))
