"""Renderer.check (python/bind_check.cpp): per-view reports as Python objects, consistent with
their own per-pixel classes, progress and cancellation."""

import numpy as np
import pytest

import sightline
from conftest import grid_camera


def test_the_default_scene_checks_clean_for_zbuffer_and_bsp(default_scene, default_renderer):
    report = default_renderer.check(default_scene.cameras["main"], ["zbuffer", "bsp"])
    assert isinstance(report, sightline.ViewReport)
    assert report.name == "view0" and report.camera == default_scene.cameras["main"]
    assert list(report.methods) == ["zbuffer", "bsp"]
    assert report.error_pixels == 0
    z = report.methods["zbuffer"]
    assert z.method == "zbuffer" and z.error_pixels == 0 and z.errors == []
    c = z.comparison
    assert c.pixels == 960 * 540
    assert c.agree + c.all.total == c.pixels
    assert 0 < c.depth_rel_max < 1e-6 and c.depth_samples > 0
    # The veil is translucent: the painter's colour is compared with the all-hits reference.
    assert z.color is None
    color = report.methods["bsp"].color
    assert color is not None and color.unexplained == 0 and color.first_unexplained is None


def test_the_per_pixel_classes_add_up_to_the_counts(default_scene, default_renderer):
    report = default_renderer.check(default_scene.cameras["grazing"], "zbuffer")
    method = report.methods["zbuffer"]
    classes = method.classes
    assert classes.shape == (450, 800) and classes.dtype == np.uint8 and not classes.flags.writeable
    counts = method.comparison.all
    assert np.count_nonzero(classes == 0) == method.comparison.agree
    assert np.count_nonzero(classes == 1) == counts.edge > 0
    assert np.count_nonzero(classes == 2) == counts.depth_tie
    assert np.count_nonzero(classes == 3) == counts.error == 0
    assert classes.base is method  # a view of the report's buffer


def test_all_methods_at_coarse_snapping_have_explained_edges_and_list_their_errors(small_scene):
    # At 1 sub-pixel bit the rasterizers move edges by up to half a pixel: many `edge` pixels,
    # which the tolerance (it follows subpixel_bits) explains. The ray caster is the reference.
    renderer = sightline.Renderer(small_scene)
    report = renderer.check(grid_camera(), "all", subpixel_bits=1, max_listed_errors=3)
    assert list(report.methods) == sightline.methods()
    for name, method in report.methods.items():
        assert len(method.errors) == min(3, method.error_pixels)
        assert method.error_pixels == 0, name
        if name == "raycast":
            assert method.comparison.agree == method.comparison.pixels
        else:
            assert method.comparison.all.edge > 0, name


def test_several_views_give_one_report_each_named(default_scene, default_renderer):
    cameras = [default_scene.cameras["main"], default_scene.cameras["top"]]
    seen = []
    reports = default_renderer.check(cameras, names=["a", "b"], progress=lambda done, total: seen.append((done, total)))
    assert [r.name for r in reports] == ["a", "b"]
    assert [r.camera for r in reports] == cameras
    assert seen[-1] == (2, 2)
    with pytest.raises(ValueError, match="^names: 1 names for 2 cameras$"):
        default_renderer.check(cameras, names=["a"])


def test_a_progress_callback_returning_false_cancels_the_check(default_scene, default_renderer):
    cameras = [default_scene.cameras["main"]] * 3
    calls = []

    def stop_after_first(done, total):
        calls.append(done)
        return False

    with pytest.raises(sightline.Cancelled, match="check: cancelled"):
        default_renderer.check(cameras, progress=stop_after_first)
    assert calls == [1]  # nothing after the cancelling report


def test_unknown_methods_are_value_errors(default_scene, default_renderer):
    with pytest.raises(ValueError, match=r"^method: unknown method 'painter' \(known: zbuffer, raycast, bsp"):
        default_renderer.check(default_scene.cameras["main"], ["painter"])
    with pytest.raises(ValueError, match="^methods: empty list$"):
        default_renderer.check(default_scene.cameras["main"], [])
