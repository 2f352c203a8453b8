"""Reading a real RGB-D frame (``perceive --color C.png --depth D.png``) within stated limits.

Every check that can be made on the file header is made before any pixel is decoded, so a
huge frame or a PNG decompression bomb costs a few bytes of reading, not gigabytes. The rules
(each refusal is one sentence naming the flag and the file):

- size: width and height in [MIN_SIDE, MAX_SIDE] and at most MAX_PIXELS pixels (a Kinect v1
  frame is 640x480; 1280x1024 is its largest mode);
- depth: one channel of 16 or 32 bits (a 16-bit PNG in mm, or 32-bit integer / float);
  8-bit depth is refused (it cannot hold millimetres over the Kinect's range);
- the colour and depth images have the same size;
- intrinsics and the depth scale are finite; fx, fy in [FOCAL_RANGE]; cx, cy inside the image;
- depth range: at least MIN_VALID of the pixels read between MIN_DEPTH_M and MAX_DEPTH_M
  (all-zero or saturated depth has none), and those readings span at least MIN_SPREAD_M
  (a flat frame has no support plane and no objects to find).
"""
from __future__ import annotations

import math
import struct
import warnings
from pathlib import Path

import numpy as np

from perception.errors import PerceptionError

MIN_SIDE, MAX_SIDE = 64, 2048
MAX_PIXELS = 1280 * 1024
FOCAL_RANGE = (50.0, 5000.0)
MIN_DEPTH_M, MAX_DEPTH_M = 0.2, 10.0
MIN_VALID = 0.05
MIN_SPREAD_M = 0.01
MAX_FILE_BYTES = 64 * 1024 * 1024
_PNG = b"\x89PNG\r\n\x1a\n"


def png_header(path: Path) -> tuple[int, int, int, int] | None:
    """(width, height, bit depth, colour type) from a PNG's IHDR, or None if not a PNG."""
    with open(path, "rb") as f:
        head = f.read(33)
    if len(head) < 33 or not head.startswith(_PNG) or head[12:16] != b"IHDR":
        return None
    width, height, bits, ctype = struct.unpack(">IIBB", head[16:26])
    return width, height, bits, ctype


def _check_size(flag: str, path: str, width: int, height: int) -> None:
    if not (MIN_SIDE <= width <= MAX_SIDE and MIN_SIDE <= height <= MAX_SIDE) or width * height > MAX_PIXELS:
        raise PerceptionError(f"{flag} {path}: the image is {width}x{height}; frames must be between "
                              f"{MIN_SIDE}x{MIN_SIDE} and {MAX_SIDE}x{MAX_SIDE} pixels and at most "
                              f"{MAX_PIXELS:,} pixels (e.g. the Kinect's 640x480)")


def _open(flag: str, path: str, depth: bool):
    """Open an image lazily (header only) after the file-level checks; returns the PIL image."""
    from PIL import Image, UnidentifiedImageError  # noqa: PLC0415

    p = Path(path)
    try:
        if not p.is_file():
            raise PerceptionError(f"{flag} {path}: file not found")
        if p.stat().st_size > MAX_FILE_BYTES:
            raise PerceptionError(f"{flag} {path}: the file is {p.stat().st_size:,} bytes; "
                                  f"the limit is {MAX_FILE_BYTES:,}")
        head = png_header(p)
    except OSError as e:
        raise PerceptionError(f"{flag} {path}: cannot read the file ({e.strerror or e})") from None
    if head is not None:
        _check_size(flag, path, head[0], head[1])
        if depth and not (head[3] == 0 and head[2] == 16):
            raise PerceptionError(f"{flag} {path}: a depth PNG must be 16-bit grayscale (millimetres); this one "
                                  f"has {head[2]}-bit samples of colour type {head[3]}")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            im = Image.open(p)
    except (Image.DecompressionBombError, Image.DecompressionBombWarning):
        raise PerceptionError(f"{flag} {path}: the image is far too large; frames are at most "
                              f"{MAX_PIXELS:,} pixels") from None
    except (UnidentifiedImageError, OSError, ValueError, SyntaxError) as e:
        raise PerceptionError(f"{flag} {path}: not a readable image ({type(e).__name__}); "
                              "give a PNG file") from None
    _check_size(flag, path, *im.size)
    if depth and im.mode not in ("I;16", "I;16B", "I;16L", "I", "F"):
        raise PerceptionError(f"{flag} {path}: depth must be one channel of 16 or 32 bits (e.g. a 16-bit PNG "
                              f"in mm); this image is mode {im.mode}")
    return im


def _decode(flag: str, path: str, im) -> None:
    try:
        im.load()
    except (OSError, ValueError, SyntaxError, struct.error, EOFError) as e:
        raise PerceptionError(f"{flag} {path}: the image data is damaged or truncated ({type(e).__name__}); "
                              "export it again") from None


def check_intrinsics(width: int, height: int, depth_scale: float, fx: float, fy: float, cx: float, cy: float) -> None:
    """PerceptionError unless the depth scale and intrinsics are finite and plausible for the image."""
    values = {"--depth-scale": depth_scale, "--fx": fx, "--fy": fy, "--cx": cx, "--cy": cy}
    for flag, v in values.items():
        if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v):
            raise PerceptionError(f"{flag} must be a finite number, got {v!r}")
    if depth_scale <= 0:
        raise PerceptionError(f"--depth-scale must be positive (depth units per metre), got {depth_scale}")
    for flag, f in (("--fx", fx), ("--fy", fy)):
        if not FOCAL_RANGE[0] <= f <= FOCAL_RANGE[1]:
            raise PerceptionError(f"{flag} {f:g} is not a focal length in pixels in [{FOCAL_RANGE[0]:g}, "
                                  f"{FOCAL_RANGE[1]:g}] (the Kinect's is 525)")
    if not (0 <= cx <= width and 0 <= cy <= height):
        raise PerceptionError(f"the principal point (--cx {cx:g}, --cy {cy:g}) must lie inside the "
                              f"{width}x{height} image")


def check_depth(depth_m: np.ndarray, path: str) -> None:
    """PerceptionError unless enough pixels read a plausible, non-flat depth (see module rules)."""
    d = np.asarray(depth_m)
    valid = np.isfinite(d) & (d >= MIN_DEPTH_M) & (d <= MAX_DEPTH_M)
    share = float(valid.mean()) if d.size else 0.0
    if share < MIN_VALID:
        raise PerceptionError(f"--depth {path}: only {share:.1%} of the pixels read a depth between "
                              f"{MIN_DEPTH_M} and {MAX_DEPTH_M} m (all zero, saturated or wrong --depth-scale?); "
                              f"at least {MIN_VALID:.0%} must")
    lo, hi = np.percentile(d[valid], [1, 99])
    if hi - lo < MIN_SPREAD_M:
        raise PerceptionError(f"--depth {path}: the depth is flat (98% of readings within {(hi - lo) * 1000:.1f} mm); "
                              "there is no support plane with objects on it to find")


def read_rgbd(color: str, depth: str, depth_scale: float, fx: float, fy: float, cx: float, cy: float):
    """A real RGB-D frame from two image files, checked by the module's rules before decoding."""
    from perception.cloud import RGBDFrame  # noqa: PLC0415
    from robot.rgbd import Intrinsics  # noqa: PLC0415

    cim = _open("--color", color, depth=False)
    dim = _open("--depth", depth, depth=True)
    if cim.size != dim.size:
        raise PerceptionError(f"--color {color} is {cim.size[0]}x{cim.size[1]} but --depth {depth} is "
                              f"{dim.size[0]}x{dim.size[1]}; give registered images of the same size")
    width, height = dim.size
    check_intrinsics(width, height, depth_scale, fx, fy, cx, cy)
    _decode("--color", color, cim)
    _decode("--depth", depth, dim)
    rgb = np.asarray(cim.convert("RGB"), np.uint8)
    d = np.asarray(dim)
    if d.ndim != 2 or d.shape != (height, width):
        raise PerceptionError(f"--depth {depth}: expected a single-channel depth image, got shape {d.shape}")
    metres = d.astype(np.float32) / np.float32(depth_scale)
    check_depth(metres, depth)
    metres[~(np.isfinite(metres) & (metres >= MIN_DEPTH_M) & (metres <= MAX_DEPTH_M))] = 0.0   # no reading
    return RGBDFrame(rgb=rgb, depth=metres, intrinsics=Intrinsics(int(width), int(height), fx, fy, cx, cy))
