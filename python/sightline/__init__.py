"""Sightline: what does a viewer see?

An exact fixed-point z-buffer, a BSP painter and an Embree ray caster over one scene, checked
against each other pixel by pixel. Frames come back as numpy views of the engine's buffers.

    import sightline
    scene = sightline.Scene.load("data/default/scene.json")
    renderer = sightline.Renderer(scene)
    frame = renderer.render(scene.cameras["main"])
    frame.depth, frame.id, frame.color   # float32 [H, W], uint32 [H, W], float32 [H, W, 3] linear RGB

Errors: every error is a sightline.Error with `kind` (a sightline.ErrorKind), `subject` (the file
or option at fault) and `detail`, str() being the engine's message "<subject>: <detail>". Each kind
has its class, which also derives from the built-in such a problem raises:

    InvalidArgumentError(Error, ValueError)           a bad option, camera, array or value
    FileIoError(Error, OSError)                       a file that cannot be found, read or written
    FileFormatError(Error, OSError, ValueError)       malformed, truncated or unsupported content
    FileStaleError(FileFormatError)                   a BSP file made for another scene: rebuild it
    BudgetExceededError(Error, MemoryError)           more memory than the budget allows
    Cancelled(Error)                                  a progress callback returned False
    InternalError(Error, RuntimeError)                a bug in Sightline

Ctrl-C stops long work (batches of views, BSP builds) with KeyboardInterrupt.
"""

from ._sightline import (  # noqa: F401
    NO_HIT,
    BspTree,
    BudgetExceededError,
    Camera,
    Cancelled,
    ClassCounts,
    ColorStats,
    Comparison,
    Error,
    ErrorKind,
    ErrorPixel,
    FileFormatError,
    FileIoError,
    FileStaleError,
    Frame,
    FrameBatch,
    FramePixel,
    FrameReport,
    InternalError,
    InvalidArgumentError,
    Mesh,
    MeshInfo,
    MethodReport,
    PixelClass,
    Renderer,
    Scene,
    ViewReport,
    __version__,
    build_bsp,
    methods,
    read_cameras,
)

__all__ = [
    "NO_HIT",
    "BspTree",
    "BudgetExceededError",
    "Camera",
    "Cancelled",
    "ClassCounts",
    "ColorStats",
    "Comparison",
    "Error",
    "ErrorKind",
    "ErrorPixel",
    "FileFormatError",
    "FileIoError",
    "FileStaleError",
    "Frame",
    "FrameBatch",
    "FramePixel",
    "FrameReport",
    "InternalError",
    "InvalidArgumentError",
    "Mesh",
    "MeshInfo",
    "MethodReport",
    "PixelClass",
    "Renderer",
    "Scene",
    "ViewReport",
    "build_bsp",
    "methods",
    "read_cameras",
]

# The classes live in the extension module; name them after the package, so that reprs, help()
# and pickles say sightline.Scene (pickle finds them here, through the imports above).
for _name in __all__:
    _obj = globals()[_name]
    if isinstance(_obj, type):
        _obj.__module__ = __name__
del _name, _obj
