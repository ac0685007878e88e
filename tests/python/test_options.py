"""Render options as keyword arguments (python/options.cpp): names as the command spells them,
unknown keywords and bad values refused with messages naming them, each option reaching the
engine."""

import numpy as np
import pytest

import sightline


@pytest.fixture(scope="module")
def main(default_scene):
    return default_scene.cameras["main"]


@pytest.mark.parametrize(
    "options, error, message",
    [
        ({"subpixel_bit": 8}, TypeError, r"^render\(\) got an unexpected keyword argument 'subpixel_bit' \(render options: color, subpixel_bits"),
        ({"subpixel_bits": 0}, ValueError, r"^RenderOptions::subpixel_bits: must be in 1\.\.16, got 0$"),
        ({"subpixel_bits": "8"}, ValueError, "^subpixel_bits: expected int, got str$"),
        ({"cull": "maybe"}, ValueError, r"^cull: unknown value 'maybe' \(known: auto, on, off\)$"),
        ({"raster": "slow"}, ValueError, r"^raster: unknown value 'slow' \(known: fast, reference\)$"),
        ({"isa": "neon"}, ValueError, r"^isa: unknown value 'neon'"),
        ({"depth_format": "fixed32"}, ValueError, r"^depth_format: unknown value 'fixed32' \(known: inverse-w, fixed16"),
        ({"threads": -1}, ValueError, r"^RenderOptions::threads: must be 0\.\.4096 \(0: all cores\), got -1$"),
        ({"threads": 10**6}, ValueError, r"^RenderOptions::threads: must be 0\.\.4096 \(0: all cores\), got 1000000$"),
        ({"memory_budget_bytes": -1}, ValueError, "^memory_budget_bytes: expected int >= 0, got -1, out of range$"),
        ({"threads": 2**40}, ValueError, "^threads: expected int, got 1099511627776, out of range$"),
        # (The fast z-buffer path does not check the budget yet: the reference path does.)
        ({"memory_budget_bytes": 1000, "raster": "reference"}, sightline.BudgetExceededError, "^image: needs about 10 MiB for a 960x540 frame"),
    ],
)
def test_bad_options_are_refused_naming_them(default_renderer, main, options, error, message):
    with pytest.raises(error, match=message):
        default_renderer.render(main, **options)


def test_unknown_methods_are_value_errors_listing_the_methods(default_renderer, main):
    with pytest.raises(ValueError, match=r"^method: unknown method 'zbuf' \(known: zbuffer, raycast, bsp, depthsort, scanline, warnock\)$"):
        default_renderer.render(main, "zbuf")
    with pytest.raises(ValueError, match="^bvh_quality: unknown value 'best'"):
        sightline.Renderer(default_renderer.scene, bvh_quality="best")


def test_the_reference_path_gives_the_fast_paths_frame(default_renderer, main):
    fast = default_renderer.render(main, raster="fast")
    reference = default_renderer.render(main, raster="reference")
    np.testing.assert_array_equal(fast.id, reference.id)
    np.testing.assert_array_equal(fast.depth.view(np.uint32), reference.depth.view(np.uint32))
    assert fast.stats["fast_path"] and not reference.stats["fast_path"]


def test_options_reach_the_engine(default_renderer, main):
    base = default_renderer.render(main)
    coarse = default_renderer.render(main, subpixel_bits=2)
    assert np.count_nonzero(coarse.id != base.id) > 0  # edges move with the snapping
    fixed16 = default_renderer.render(main, depth_format="fixed16")
    assert not fixed16.stats["fast_path"]  # other depth formats run on the reference path
    for cull in ("auto", "on", "off"):
        stats = default_renderer.render(main, cull=cull).stats
        assert (stats["primitives"]["culled_backface"] == 0) == (cull == "off")
    one = default_renderer.render(main, threads=1, isa="scalar")
    np.testing.assert_array_equal(one.id, base.id)
    assert one.stats["binning"]["isa"] == "scalar"
