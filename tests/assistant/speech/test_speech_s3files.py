"""sendump expansion and Sphinx-III float files, on hand-built bytes with known answers."""
from __future__ import annotations

import struct

import numpy as np
import pytest

from assistant.speech.s3files import read_sendump, write_s3
from assistant.speech.errors import SpeechError


def _strings(*items: str) -> bytes:
    out = b""
    for s in items:
        b = s.encode() + b"\0"
        out += struct.pack("<I", len(b)) + b
    return out + struct.pack("<I", 0)


def _sendump(raw: np.ndarray, header: tuple[str, ...] = ("cluster_count 0", "feature_count 2")) -> bytes:
    streams, codewords, senones = raw.shape
    return (_strings("BEGIN FILE FORMAT DESCRIPTION", *header)
            + struct.pack("<II", codewords, senones) + raw.astype(np.uint8).tobytes())


def test_sendump_expands_to_normalised_weights(tmp_path):
    raw = np.zeros((2, 3, 2), dtype=np.uint8)     # streams, codewords, senones
    raw[0, :, 0] = [0, 0, 0]                      # equal weights
    raw[1, :, 1] = [0, 255, 255]                  # one codeword all but certain
    path = tmp_path / "sendump"
    path.write_bytes(_sendump(raw))
    w = read_sendump(path)
    assert w.shape == (2, 2, 3)                   # senones, streams, codewords
    assert np.allclose(w.sum(axis=2), 1.0)
    assert np.allclose(w[0, 0], 1 / 3)
    assert w[1, 1, 0] > 0.999 and w[1, 1, 1] < 1e-6


def test_sendump_errors_say_what_is_wrong(tmp_path):
    raw = np.zeros((2, 3, 2), dtype=np.uint8)
    (tmp_path / "short").write_bytes(_sendump(raw)[:-3])
    with pytest.raises(SpeechError, match="truncated"):
        read_sendump(tmp_path / "short")
    (tmp_path / "clustered").write_bytes(_sendump(raw, ("cluster_count 4", "feature_count 2")))
    with pytest.raises(SpeechError, match="cluster"):
        read_sendump(tmp_path / "clustered")


def test_write_s3_layout(tmp_path):
    a = np.arange(24, dtype=np.float32).reshape(2, 3, 4)
    write_s3(tmp_path / "m", a)
    data = (tmp_path / "m").read_bytes()
    start = data.index(b"endhdr\n") + 7
    assert data.startswith(b"s3\nversion 1.0\n") and start % 4 == 0
    assert struct.unpack_from("<iIIII", data, start) == (0x11223344, 2, 3, 4, 24)
    assert np.array_equal(np.frombuffer(data, "<f4", offset=start + 20), a.ravel())
    with pytest.raises(ValueError):
        write_s3(tmp_path / "bad", np.zeros((2, 2)))
