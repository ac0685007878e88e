"""Sightline: what does a viewer see?

An exact fixed-point z-buffer, a BSP painter and an Embree ray caster over one scene, checked
against each other pixel by pixel. Frames come back as numpy views of the engine's buffers.

    import sightline
    scene = sightline.Scene.load("data/default/scene.json")
    renderer = sightline.Renderer(scene)
    frame = renderer.render(scene.cameras["main"])
    frame.depth, frame.id, frame.color   # float32 [H, W], uint32 [H, W], float32 [H, W, 3] linear RGB

Errors: sightline.Cancelled when a progress callback returns False; OSError from calls that
read or write a file (Scene.load, BspTree.load / save / read_info); ValueError for any other bad
input. Every message is the engine's.
"""

from ._sightline import (  # noqa: F401
    NO_HIT,
    BspTree,
    Camera,
    Cancelled,
    ClassCounts,
    ColorStats,
    Comparison,
    ErrorPixel,
    Frame,
    FrameBatch,
    Mesh,
    MeshInfo,
    MethodReport,
    Renderer,
    Scene,
    ViewReport,
    __version__,
    build_bsp,
    methods,
)

__all__ = [
    "NO_HIT",
    "BspTree",
    "Camera",
    "Cancelled",
    "ClassCounts",
    "ColorStats",
    "Comparison",
    "ErrorPixel",
    "Frame",
    "FrameBatch",
    "Mesh",
    "MeshInfo",
    "MethodReport",
    "Renderer",
    "Scene",
    "ViewReport",
    "build_bsp",
    "methods",
]

# The classes live in the extension module; name them after the package, so that reprs, help()
# and pickles say sightline.Scene (pickle finds them here, through the imports above).
for _name in __all__:
    _obj = globals()[_name]
    if isinstance(_obj, type):
        _obj.__module__ = __name__
del _name, _obj
