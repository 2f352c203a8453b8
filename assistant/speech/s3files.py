"""Sphinx model files that adaptation needs in another form than pocketsphinx's wheel ships them.

The wheel's en-us model keeps its mixture weights only as ``sendump`` (8-bit quantised log
weights, pocketsphinx's compact form); sphinxtrain's ``bw`` and ``map_adapt`` read the float
``mixture_weights`` file (Sphinx-III binary format). ``read_sendump`` expands the quantised
weights, ``write_s3`` writes a Sphinx-III float array. Layouts as documented in the files' own
headers (sendump) and by sphinxtrain's s3 file readers.
"""
from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

from assistant.speech.errors import SpeechError

_LOG_BASE = 1.0001          # pocketsphinx's logmath base for the quantised weights
_BYTE_ORDER_MAGIC = 0x11223344


def _header_strings(data: bytes, path: Path) -> tuple[dict[str, int], int]:
    """sendump's length-prefixed strings up to the 0 terminator: numeric ``key value`` pairs, offset."""
    values: dict[str, int] = {}
    offset = 0
    for _ in range(10000):
        if offset + 4 > len(data):
            break
        (n,) = struct.unpack_from("<I", data, offset)
        offset += 4
        if n == 0:
            return values, offset
        parts = data[offset:offset + n].rstrip(b"\0").decode("latin-1").split()
        offset += n
        if len(parts) == 2 and parts[1].isdigit():
            values[parts[0]] = int(parts[1])
    raise SpeechError(f"{path}: not a sendump file (its header never ends)")


def read_sendump(path: str | Path) -> np.ndarray:
    """Mixture weights (senones, feature streams, codewords) from a ``sendump``; each row sums to 1."""
    path = Path(path)
    data = path.read_bytes()
    header, offset = _header_strings(data, path)
    if header.get("cluster_count", 0) != 0:
        raise SpeechError(f"{path}: clustered sendump files (cluster_count > 0) are not supported")
    streams = header.get("feature_count")
    if not streams:
        raise SpeechError(f"{path}: sendump header names no feature_count")
    codewords, senones = struct.unpack_from("<II", data, offset)
    offset += 8
    size = streams * codewords * senones
    if len(data) - offset < size:
        raise SpeechError(f"{path}: truncated ({len(data) - offset} of {size} weight bytes)")
    raw = np.frombuffer(data, dtype=np.uint8, count=size, offset=offset).reshape(streams, codewords, senones)
    shift = header.get("mixw_shift", 10)
    weights = np.power(_LOG_BASE, -(raw.astype(np.float64) * (1 << shift))).transpose(2, 0, 1)
    return weights / weights.sum(axis=2, keepdims=True)


def write_s3(path: str | Path, array: np.ndarray) -> None:
    """Write a 3-D float array in the Sphinx-III binary format (version 1.0, no checksum)."""
    a = np.ascontiguousarray(array, dtype="<f4")
    if a.ndim != 3:
        raise ValueError(f"write_s3 writes 3-D arrays; got shape {a.shape}")
    head = b"s3\nversion 1.0\n"
    pad = (len(head) + len(b"endhdr\n")) & 3          # the data starts on a 4-byte boundary
    head += (b" " * (4 - pad) if pad else b"") + b"endhdr\n"
    with open(path, "wb") as f:
        f.write(head)
        f.write(struct.pack("<i", _BYTE_ORDER_MAGIC))
        f.write(struct.pack("<IIII", *a.shape, a.size))
        f.write(a.tobytes())

