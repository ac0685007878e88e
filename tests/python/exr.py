"""A minimal OpenEXR reader in numpy, independent of the engine (OpenImageIO has no Python module
here): single-part scanline files, uncompressed or ZIP/ZIPS compressed, channels of type UINT,
HALF and FLOAT. Enough to read `sightline render --aov` bit for bit; raises ValueError otherwise.

Format: OpenEXR file layout (magic, version, attributes, offset table, chunks) and the ZIP
compressor (zlib, then the byte predictor and the two-half interleave undone), as documented in
"The OpenEXR File Layout" and ImfZip.cpp.
"""

import struct
import zlib

import numpy as np

_MAGIC = 20000630
_TYPES = {0: np.dtype("<u4"), 1: np.dtype("<f2"), 2: np.dtype("<f4")}
_LINES_PER_CHUNK = {0: 1, 2: 1, 3: 16}  # NO_COMPRESSION, ZIPS_COMPRESSION, ZIP_COMPRESSION


def _cstring(data, pos):
    end = data.index(b"\0", pos)
    return data[pos:end].decode(), end + 1


def _header(data):
    magic, version = struct.unpack_from("<ii", data, 0)
    if magic != _MAGIC:
        raise ValueError("not an OpenEXR file")
    if version & 0x1E00:  # tiled, long names, deep data or multi-part
        raise ValueError(f"unsupported OpenEXR flags {version:#x}")
    attributes, pos = {}, 8
    while data[pos] != 0:
        name, pos = _cstring(data, pos)
        kind, pos = _cstring(data, pos)
        (size,) = struct.unpack_from("<i", data, pos)
        attributes[name] = (kind, data[pos + 4 : pos + 4 + size])
        pos += 4 + size
    return attributes, pos + 1


def _channels(raw):
    channels, pos = [], 0
    while raw[pos] != 0:
        name, pos = _cstring(raw, pos)
        pixel_type, _linear, x_sampling, y_sampling = struct.unpack_from("<iB3xii", raw, pos)
        if (x_sampling, y_sampling) != (1, 1):
            raise ValueError("subsampled channels are not supported")
        channels.append((name, _TYPES[pixel_type]))
        pos += 16
    return channels  # stored in this (alphabetical) order


def _unzip(chunk, expected):
    raw = np.frombuffer(zlib.decompress(chunk), dtype=np.uint8)
    if raw.size != expected:
        raise ValueError("a ZIP chunk has the wrong size")
    # Undo the predictor: each byte was stored as the difference to the previous one, plus 128.
    differences = raw.astype(np.int64) - 128
    differences[0] = raw[0]  # the first byte is stored as it is
    t = (np.cumsum(differences) & 0xFF).astype(np.uint8)
    # Undo the interleave: even bytes went to the first half, odd bytes to the second.
    out = np.empty_like(t)
    half = (t.size + 1) // 2
    out[0::2] = t[:half]
    out[1::2] = t[half:]
    return out.tobytes()


def read_exr(path):
    """Returns {channel name: array [H, W]} in the channels' own types (uint32, float16, float32)."""
    data = open(path, "rb").read()
    attributes, pos = _header(data)
    channels = _channels(attributes["channels"][1])
    compression = attributes["compression"][1][0]
    if compression not in _LINES_PER_CHUNK:
        raise ValueError(f"unsupported compression {compression}")
    x0, y0, x1, y1 = struct.unpack("<iiii", attributes["dataWindow"][1])
    width, height = x1 - x0 + 1, y1 - y0 + 1
    lines = _LINES_PER_CHUNK[compression]
    chunks = (height + lines - 1) // lines
    offsets = struct.unpack_from(f"<{chunks}Q", data, pos)
    line_bytes = sum(width * dtype.itemsize for _, dtype in channels)
    images = {name: np.empty((height, width), dtype) for name, dtype in channels}
    for offset in offsets:
        y, size = struct.unpack_from("<ii", data, offset)
        n = min(lines, y1 - y + 1)
        chunk = data[offset + 8 : offset + 8 + size]
        expected = n * line_bytes
        # A chunk that would not shrink is stored uncompressed.
        block = chunk if compression == 0 or size == expected else _unzip(chunk, expected)
        at = 0
        for row in range(y - y0, y - y0 + n):
            for name, dtype in channels:
                count = width * dtype.itemsize
                images[name][row] = np.frombuffer(block, dtype, width, at)
                at += count
    return images


def _attribute(name, kind, value):
    return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(value)) + value


def write_exr(path, channels):
    """Writes an uncompressed single-part scanline file of `channels`, {name: array [H, W]} whose
    dtypes pick the pixel types (uint32 UINT, float16 HALF, float32 FLOAT): for frames of channel
    types and names the engine does not write itself."""
    kinds = {np.dtype("<u4"): 0, np.dtype("<f2"): 1, np.dtype("<f4"): 2}
    names = sorted(channels)  # the file's channel order
    arrays = [np.ascontiguousarray(channels[n], dtype=channels[n].dtype.newbyteorder("<")) for n in names]
    height, width = arrays[0].shape
    chlist = b"".join(n.encode() + b"\0" + struct.pack("<iB3xii", kinds[a.dtype], 0, 1, 1) for n, a in zip(names, arrays)) + b"\0"
    box = struct.pack("<iiii", 0, 0, width - 1, height - 1)
    header = (struct.pack("<ii", _MAGIC, 2) + _attribute("channels", "chlist", chlist)
              + _attribute("compression", "compression", b"\0") + _attribute("dataWindow", "box2i", box)
              + _attribute("displayWindow", "box2i", box) + _attribute("lineOrder", "lineOrder", b"\0")
              + _attribute("pixelAspectRatio", "float", struct.pack("<f", 1.0))
              + _attribute("screenWindowCenter", "v2f", struct.pack("<ff", 0.0, 0.0))
              + _attribute("screenWindowWidth", "float", struct.pack("<f", 1.0)) + b"\0")
    rows = [b"".join(a[y].tobytes() for a in arrays) for y in range(height)]
    offsets, pos = [], len(header) + 8 * height
    for row in rows:
        offsets.append(pos)
        pos += 8 + len(row)
    with open(path, "wb") as f:
        f.write(header + struct.pack(f"<{height}Q", *offsets))
        for y, row in enumerate(rows):
            f.write(struct.pack("<ii", y, len(row)) + row)
