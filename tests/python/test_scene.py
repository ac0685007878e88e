"""sightline.Scene and sightline.Mesh (python/bind_scene.cpp): loading, arrays in (dtypes, several
meshes with transforms, colours, opacity), read-only views out, bytes and pickling, bad input."""

import pickle

import numpy as np
import pytest

import sightline
from conftest import DEFAULT_SCENE, SOURCE_DIR, grid_scene

TRIANGLE = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=np.float64)


def test_load_reads_every_mesh_of_the_default_scene_in_order(default_scene):
    assert default_scene.source == str(DEFAULT_SCENE)
    names = [m.name for m in default_scene.meshes]
    assert names == ["terrain", "torus", "sphere", "box", "blade", "veil"]
    # Id ranges are contiguous in scene order and cover every triangle.
    first = 0
    for mesh in default_scene.meshes:
        assert mesh.first_triangle == first
        first += mesh.triangle_count
    assert first == default_scene.triangle_count == default_scene.triangles.shape[0]
    assert default_scene.meshes[5].opacity == 0.5
    assert default_scene.meshes[0].report["format"] == "off"


def test_cameras_are_the_files_cameras_by_name(default_scene):
    cameras = default_scene.cameras
    assert list(cameras) == ["main", "top", "grazing", "near_cut", "inside_sphere"]
    main = cameras["main"]
    assert (main.width, main.height, main.near, main.far, main.fov_y_deg) == (960, 540, 0.1, 30.0, 45.0)
    np.testing.assert_array_equal(main.eye, [3.2, 2.4, 5.2])


def test_from_arrays_accepts_float_and_integer_vertices_and_any_integer_faces():
    scenes = [
        sightline.Scene.from_arrays(TRIANGLE.astype(vdtype), np.array([[0, 1, 2]], dtype=fdtype))
        for vdtype in (np.float32, np.float64, np.int32)
        for fdtype in (np.int32, np.int64, np.uint16, np.uint64)
    ]
    for scene in scenes:
        np.testing.assert_array_equal(scene.vertices, TRIANGLE)
        assert scene.triangles.dtype == np.uint32
        np.testing.assert_array_equal(scene.triangles, [[0, 1, 2]])
    # Lists are accepted too (through numpy.asarray).
    listed = sightline.Scene.from_arrays(TRIANGLE.tolist(), [[0, 1, 2]])
    assert listed.to_bytes() == scenes[-1].to_bytes()


def test_several_meshes_get_transforms_colours_opacity_and_continuing_ids():
    vertices, faces = grid_scene(n=2)
    shift = np.eye(4)
    shift[:3, 3] = [10.0, 20.0, 30.0]  # row-major, as written: translation in the last column
    scene = sightline.Scene.from_meshes(
        [
            sightline.Mesh(vertices, faces, name="left"),
            sightline.Mesh(vertices.astype(np.float32), faces, transform=shift, color=(1, 0, 0), opacity=0.25, name="right"),
        ],
        name="two grids",
    )
    assert scene.source == "two grids"
    left, right = scene.meshes
    assert (left.name, right.name) == ("left", "right")
    assert right.first_triangle == left.triangle_count == faces.shape[0]
    assert right.first_vertex == left.vertex_count == vertices.shape[0]
    np.testing.assert_array_equal(right.transform, shift)
    assert right.color == (1.0, 0.0, 0.0) and right.opacity == 0.25
    moved = scene.vertices[right.first_vertex : right.first_vertex + right.vertex_count]
    np.testing.assert_allclose(moved, vertices.astype(np.float32) + [10.0, 20.0, 30.0])
    # Faces index the scene's vertex array: the second mesh's indices are offset.
    np.testing.assert_array_equal(scene.triangles[right.first_triangle :], faces + vertices.shape[0])
    np.testing.assert_array_equal(scene.triangle_mesh, [0] * faces.shape[0] + [1] * faces.shape[0])


def test_vertex_and_face_views_are_read_only_and_share_the_scenes_memory(default_scene):
    v = default_scene.vertices
    assert v.dtype == np.float64 and v.shape == (default_scene.vertex_count, 3)
    assert not v.flags.writeable
    with pytest.raises(ValueError):
        v[0, 0] = 1.0
    assert np.shares_memory(v, default_scene.vertices)  # a view, not a copy per access
    assert v.base is default_scene


def test_bytes_and_pickle_round_trip_the_whole_scene(default_scene):
    data = default_scene.to_bytes()
    again = sightline.Scene.from_bytes(data)
    assert again.to_bytes() == data
    unpickled = pickle.loads(pickle.dumps(default_scene))
    assert type(unpickled) is sightline.Scene
    assert unpickled.to_bytes() == data
    assert [m.name for m in unpickled.meshes] == [m.name for m in default_scene.meshes]
    assert list(unpickled.cameras) == list(default_scene.cameras)


def test_corrupted_bytes_are_a_value_error_with_the_engines_message(default_scene):
    data = bytearray(default_scene.to_bytes())
    data[len(data) // 2] ^= 0xFF
    with pytest.raises(ValueError, match="corrupted"):
        sightline.Scene.from_bytes(bytes(data))
    # Cut bytes fail the checksum before any field is read.
    with pytest.raises(ValueError, match="corrupted or truncated: the checksum over its 100 bytes does not match"):
        sightline.Scene.from_bytes(default_scene.to_bytes()[:100])
    with pytest.raises(ValueError, match="^scene bytes: not a Sightline scene"):
        sightline.Scene.from_bytes(b"hello world, this is not a scene at all")


@pytest.mark.parametrize(
    "vertices, faces, message",
    [
        (np.zeros((3, 2)), [[0, 1, 2]], r"^vertices: expected an array of shape \[N, 3\], got shape \(3, 2\)$"),
        (np.zeros(9), [[0, 1, 2]], r"^vertices: expected an array of shape \[N, 3\], got shape \(9,\)$"),
        (TRIANGLE, [0, 1, 2], r"^triangles: expected an array of shape \[M, 3\], got shape \(3,\)$"),
        (TRIANGLE.astype(np.complex128), [[0, 1, 2]], r"^vertices: expected real numbers \(a float or integer dtype\), got complex128$"),
        (TRIANGLE.astype(bool), [[0, 1, 2]], r"^vertices: expected real numbers \(a float or integer dtype\), got bool$"),
        (np.array([["a", "b", "c"]] * 3), [[0, 1, 2]], r"^vertices: expected real numbers \(a float or integer dtype\), got <U1$"),
        (TRIANGLE, [[0.0, 1.0, 2.0]], r"^triangles: expected integer vertex indices, got float64$"),
        (TRIANGLE, [[0, -1, 2]], r"^triangles: index -1 at \[0, 1\] is not a vertex index"),
        (TRIANGLE, [[0, 1, 2**32]], r"^triangles: index 4294967296 at \[0, 2\] is not a vertex index"),
        (TRIANGLE, [[0, 1, 3]], r"^mesh: triangle 0 uses vertex 3 \(mesh has 3\)$"),
        (np.where(np.eye(3, dtype=bool), np.nan, TRIANGLE), [[0, 1, 2]], r"^mesh: vertex 0 has a non-finite coordinate"),
        (np.full((3, 3), np.inf), [[0, 1, 2]], r"^mesh: vertex 0 has a non-finite coordinate"),
        (np.zeros((0, 3)), np.zeros((0, 3), np.int64), r"^arrays: the scene has no triangles$"),
        ([], [], r"^vertices: expected an array of shape \[N, 3\], got shape \(0,\)$"),
    ],
)
def test_bad_arrays_raise_value_error_naming_the_argument(vertices, faces, message):
    with pytest.raises(ValueError, match=message):
        sightline.Scene.from_arrays(vertices, faces)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"transform": np.eye(3)}, r"^transform: expected an array of shape \[4, 4\], got shape \(3, 3\)$"),
        ({"transform": np.zeros((4, 4))}, r"^mesh: "),
        ({"color": (1, 2)}, r"^color: expected 3 values"),
        ({"color": (0.5, 1.5, 0.5)}, r"^mesh: .*colou?r"),
        ({"opacity": 2.0}, r"^mesh: .*opacity"),
        ({"opacity": float("nan")}, r"^mesh: .*opacity"),
    ],
)
def test_bad_transform_colour_or_opacity_raise_value_error(kwargs, message):
    with pytest.raises(ValueError, match=message):
        sightline.Scene.from_arrays(TRIANGLE, [[0, 1, 2]], **kwargs)


def test_a_missing_file_is_an_os_error_naming_it(tmp_path):
    missing = tmp_path / "missing.obj"
    with pytest.raises(OSError, match=f"^{missing}: "):
        sightline.Scene.load(missing)


BAD_FILES = sorted(
    p for p in (SOURCE_DIR / "data" / "bad").iterdir() if p.suffix != ".md" and not p.name.startswith("camera_")
)


@pytest.mark.parametrize("path", BAD_FILES, ids=[p.name for p in BAD_FILES])
def test_every_bad_input_file_is_an_os_error_naming_the_file(path):
    with pytest.raises(OSError) as raised:
        sightline.Scene.load(str(path))
    # A file that cannot be read, or whose content is wrong (the latter also a ValueError).
    assert isinstance(raised.value, (sightline.FileIoError, sightline.FileFormatError)), type(raised.value)
    assert raised.value.kind in (sightline.ErrorKind.FileIo, sightline.ErrorKind.FileFormat)
    # The engine's message names the scene file or the mesh file it refers to.
    assert str(raised.value).startswith(str(path.parent)), str(raised.value)


def test_the_old_name_faces_still_works_with_a_deprecation_warning():
    vertices = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=np.float64)
    triangles = np.array([[0, 1, 2]], dtype=np.uint32)
    with pytest.warns(DeprecationWarning, match="triangles"):
        old = sightline.Scene.from_arrays(vertices, faces=triangles)
    with pytest.warns(DeprecationWarning, match="Scene.triangles"):
        np.testing.assert_array_equal(old.faces, old.triangles)
    with pytest.warns(DeprecationWarning):
        assert sightline.Mesh(vertices, faces=triangles).triangle_count == 1
    with pytest.raises(sightline.InvalidArgumentError, match="given twice"):
        sightline.Scene.from_arrays(vertices, triangles, faces=triangles)
    with pytest.raises(sightline.InvalidArgumentError, match="triangles: missing"):
        sightline.Scene.from_arrays(vertices)
    report = old.meshes[0].report
    assert report["polygons"] == report["faces"] == 1


def test_from_arrays_names_ragged_faces_instead_of_numpys_shape_error():
    vertices = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], float)
    with pytest.raises(sightline.InvalidArgumentError, match=r"^triangles: is not a rectangular array \(rows of different lengths\?\)"):
        sightline.Scene.from_arrays(vertices, [[0, 1, 2, 3], [0, 1, 2]])
