"""Malformed-file suite: >= 300 seeded bad scenes, task libraries, RGB-D pairs and WAVs.

Each case must be refused with a RobotAssistantError whose message is one line of bounded
length, within a per-case time limit (SIGALRM); any other exception is a crash, a timeout a hang.
"""
from __future__ import annotations

import random
import signal
import struct
import time
import zlib
from pathlib import Path

import numpy as np
import pytest
import yaml
from PIL import Image

from assistant.speech.audio import read_wav
from perception.rgbd_input import read_rgbd
from robot.errors import RobotAssistantError
from robot.scene import load_scene
from tasks.library import TaskLibrary

SEED = 300
CASE_SECONDS = 5
MAX_MESSAGE = 700
GOOD_SCENE = ("surface: ground\nobjects:\n  - {id: o1, name: block, color: red, at: [-0.1, 0.7]}\n"
              "  - {id: o2, name: block, color: green, on: o1}\n  - {id: o3, name: box, color: white, at: [0.15, 0.7]}\n"
              "  - {id: o4, name: apple, color: red, on: o3}\n")


def _scene_cases(rng: random.Random) -> list[tuple[str, bytes]]:
    lol = 'a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]\n' + "".join(
        f"{chr(98 + i)}: &{chr(98 + i)} [{', '.join([f'*{chr(97 + i)}'] * 9)}]\n" for i in range(9))
    fixed = {
        "non_utf8": b"objects:\n  - {id: o1, name: block, color: r\xe9d\xff, at: [0, 0.7]}\n",
        "utf16": GOOD_SCENE.encode("utf-16"),
        "deep_1000": ("objects: " + "[" * 1000 + "]" * 1000 + "\n").encode(),
        "deep_map": ("objects:\n" + "".join("  " * (i + 1) + f"k{i}:\n" for i in range(200))).encode(),
        "billion_laughs": lol.encode(),
        "billion_laughs_in_field": ("objects:\n  - {id: o1, name: block, color: *i, at: [0, 0.7]}\n" + lol).encode(),
        "second_hop_missing": b"objects:\n  - {id: o1, name: block, color: red, on: o2}\n"
                              b"  - {id: o2, name: block, color: red, on: ghost}\n",
        "huge_string": b"objects:\n  - {id: o1, name: block, color: '" + b"x" * 3_000_000 + b"', at: [0, 0.7]}\n",
        "long_label": b"objects:\n  - {id: o1, name: block, color: '" + b"y" * 100_000 + b"', at: [0, 0.7]}\n",
        "empty": b"", "null": b"~\n", "list": b"- 1\n- 2\n", "tabs": b"objects:\n\t- x\n",
        "binary": bytes(range(256)) * 4, "nul": b"objects: []\x00\n",
        "loop": b"objects:\n  - {id: a, name: block, color: red, on: b}\n  - {id: b, name: block, color: red, on: a}\n",
    }
    cases = list(fixed.items())
    base = GOOD_SCENE.encode()
    for i in range(60):                                   # truncations and byte flips of a good scene
        cut = rng.randrange(1, len(base))
        cases.append((f"trunc{i}", base[:cut] + b"]{: &*\n"[rng.randrange(7):]))
    mutations = [("id", "[1, 2]"), ("name", "glorp"), ("color", "{a: 1}"), ("at", "[0.0]"), ("at", "[.nan, 0.7]"),
                 ("at", "[5, 5]"), ("at", "'x'"), ("size", "[1, 2, 3]"), ("size", "[-1, 0, 0]"), ("yaw_deg", ".inf"),
                 ("yaw_deg", "'north'"), ("on", "o1"), ("on", "[o1]"), ("shape", "7"), ("material", "lava"),
                 ("colour", "red"), ("id", "''"), ("id", "'a b'"), ("name", "null"), ("at", "[1e308, 1e308]")]
    for i in range(80):
        key, value = mutations[i % len(mutations)]
        obj = {"id": "o1", "name": "block", "color": "red", "at": "[0, 0.7]"}
        obj[key] = value
        if rng.random() < 0.3:
            obj.pop(rng.choice(list(obj)))
        text = "objects:\n  - {" + ", ".join(f"{k}: {v}" for k, v in obj.items()) + "}\n"
        if rng.random() < 0.3:
            text += "  - {id: o1, name: block, color: red, at: [0, 0.7]}\n"       # duplicate / overlap
        cases.append((f"mut{i}_{key}", text.encode()))
    for i, top in enumerate(["surface: moon", "table_height: 9", "objects: 5", "objects: {a: 1}", "extra: 1",
                             "surface: [ground]", "table_height: .nan", "objects: [1, 2]", "? [a]\n: 1"]):
        cases.append((f"top{i}", f"{top}\n".encode() + (b"objects: []\n" if "objects" not in top else b"")))
    many = "objects:\n" + "".join(f"  - {{id: o{i}, name: block, color: red, at: [0, 0.7]}}\n" for i in range(1700))
    cases.append(("1700_overlapping", many.encode()))
    return cases


def _task_cases(rng: random.Random, good: str) -> list[tuple[str, bytes]]:
    cases = [(f"trunc{i}", good.encode()[:rng.randrange(1, len(good) - 1)]) for i in range(40)]
    swaps = [("goal: partition", "goal: [partition]"), ("group_by: color", "group_by: 5"),
             ("taught_objects: 4", "taught_objects: four"), ("relation: in", "relation: {}"),
             ("count: 2", "count: 7"), ("version: 2", "version: 9"), ("word: sort", "word: [sort]"),
             ("name: block", "name: [block]"), ("value: red", "value: {x: 1}"), ("attribute: color", "attribute: smell"),
             ("- shape", "- 5"), ("attributes: {}", "attributes: [color]"), ("order: largest_bottom", "order: up"),
             ("tasks:", "tasks: 5\nold:"), ("named_criterion: color", "named_criterion: [x]")]
    for i, (a, b) in enumerate(swaps * 2):
        cases.append((f"swap{i}", good.replace(a, b, 1).encode()))
    cases += [("mapping_5", good.replace("mapping:\n", "mapping: 5\nzz:\n", 1).encode()),
              ("non_utf8", good.encode().replace(b"sort", b"s\xffrt", 1)), ("bomb", b"a: &a [1]\nb: [*a, *a]\n"),
              ("deep", b"tasks: " + b"[" * 500 + b"]" * 500), ("big", b"#" * (3 * 1024 * 1024))]
    return cases


def _png(path: Path, array: np.ndarray) -> Path:
    Image.fromarray(array).save(path)
    return path


def _fake_png_header(path: Path, width: int, height: int, bits: int = 16, ctype: int = 0) -> Path:
    ihdr = struct.pack(">IIBBBBB", width, height, bits, ctype, 0, 0, 0)
    chunk = b"IHDR" + ihdr
    body = struct.pack(">I", 13) + chunk + struct.pack(">I", zlib.crc32(chunk))
    idat = zlib.compress(b"\x00" * 1000)
    body += struct.pack(">I", len(idat)) + b"IDAT" + idat + struct.pack(">I", zlib.crc32(b"IDAT" + idat))
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + body)
    return path


def _rgbd_cases(rng: random.Random, d: Path) -> list[tuple[str, tuple]]:
    h, w = 48 * 2, 64 * 2
    color = _png(d / "c.png", np.full((h, w, 3), 120, np.uint8))
    good_depth = (900 + 300 * np.linspace(0, 1, h)[:, None] * np.ones((1, w))).astype(np.uint16)
    K = (1000.0, 525.0, 525.0, w / 2, h / 2)
    out = []

    def pair(name, depth_arr=None, depth_path=None, color_path=color, intr=K):
        dp = depth_path or _png(d / f"{name}.png", depth_arr)
        out.append((name, (str(color_path), str(dp), *intr)))

    pair("all_zero", np.zeros((h, w), np.uint16))
    pair("saturated", np.full((h, w), 65535, np.uint16))
    pair("flat", np.full((h, w), 1000, np.uint16))
    pair("8bit", (good_depth // 8).astype(np.uint8))
    pair("rgb_depth", np.dstack([good_depth.astype(np.uint8)] * 3))
    pair("1x1", np.ones((1, 1), np.uint16) * 1000, color_path=_png(d / "c1.png", np.zeros((1, 1, 3), np.uint8)))
    pair("column", np.ones((h, 1), np.uint16) * 1000, color_path=_png(d / "col.png", np.zeros((h, 1, 3), np.uint8)))
    pair("size_mismatch", good_depth[:, : w // 2].copy())
    pair("huge_header", depth_path=_fake_png_header(d / "huge.png", 8000, 8000))
    pair("bomb_header", depth_path=_fake_png_header(d / "bomb.png", 15000, 15000))
    pair("bomb_color", good_depth, color_path=_fake_png_header(d / "bombc.png", 15000, 15000, 8, 2))
    pair("truncated", depth_path=_fake_png_header(d / "trunc.png", w, h))
    (d / "garbage.png").write_bytes(bytes(rng.randrange(256) for _ in range(500)))
    pair("garbage", depth_path=d / "garbage.png")
    pair("missing", depth_path=d / "nope.png")
    for i, intr in enumerate([(1000.0, float("nan"), 525.0, w / 2, h / 2), (1000.0, 525.0, float("inf"), w / 2, h / 2),
                              (0.0, 525.0, 525.0, w / 2, h / 2), (-1.0, 525.0, 525.0, w / 2, h / 2),
                              (float("nan"), 525.0, 525.0, w / 2, h / 2), (1000.0, 1e9, 525.0, w / 2, h / 2),
                              (1000.0, 525.0, 525.0, -5.0, h / 2), (1000.0, 525.0, 525.0, w / 2, 1e6),
                              (1000.0, 0.0, 525.0, w / 2, h / 2), (1000.0, 525.0, 525.0, float("nan"), h / 2)]):
        pair(f"intrinsics{i}", good_depth, intr=intr)
    for i in range(20):                                   # random mostly-invalid depth
        arr = np.zeros((h, w), np.uint16)
        mask = np.random.default_rng(SEED + i).random((h, w)) < rng.uniform(0.0, 0.04)
        arr[mask] = 1000
        pair(f"sparse{i}", arr)
    return out


def _wav_cases(rng: random.Random, d: Path) -> list[tuple[str, Path]]:
    from scipy.io import wavfile

    out = []

    def wav(name, rate, data):
        p = d / f"{name}.wav"
        wavfile.write(str(p), rate, data)
        out.append((name, p))

    tone = lambda n: (8000 * np.sin(np.arange(n) / 7.0)).astype(np.int16)       # noqa: E731
    wav("8khz", 8000, tone(8000))
    wav("11khz", 11025, tone(11025))
    wav("long_31s", 16000, tone(16000 * 31))
    wav("ten_minutes", 8000 * 2, np.zeros(16000 * 600, np.int16))
    wav("float_loud", 16000, np.full(1600, 3.0, np.float32))
    wav("float_nan", 16000, np.full(1600, np.nan, np.float32))
    wav("float_inf", 16000, np.full(1600, np.inf, np.float64))
    wav("six_channels", 16000, np.zeros((1600, 6), np.int16))
    wav("rate_1", 1, tone(10))
    for i in range(12):
        p = d / f"junk{i}.wav"
        good = d / "good.wav"
        wavfile.write(str(good), 16000, tone(1600))
        raw = bytearray(good.read_bytes())
        cut = rng.randrange(4, 60)
        p.write_bytes(bytes(raw[:cut]) + bytes(rng.randrange(256) for _ in range(rng.randrange(0, 40))))
        out.append((f"junk{i}", p))
    (d / "text.wav").write_text("not audio at all")
    out.append(("text", d / "text.wav"))
    out.append(("missing", d / "nope.wav"))
    return out


class _Hang(Exception):
    pass


def _run(fn) -> str:
    """'refused' (one bounded line), 'accepted', 'crashed: ...' or 'hung'."""
    def alarm(signum, frame):
        raise _Hang()

    old = signal.signal(signal.SIGALRM, alarm)
    signal.alarm(CASE_SECONDS)
    try:
        fn()
        return "accepted"
    except RobotAssistantError as e:
        msg = str(e)
        return "refused" if msg and "\n" not in msg and len(msg) <= MAX_MESSAGE else f"crashed: bad message {msg[:200]!r}"
    except _Hang:
        return "hung"
    except Exception as e:                       # noqa: BLE001 (what the suite is looking for)
        return f"crashed: {type(e).__name__}: {str(e)[:200]}"
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


@pytest.fixture(scope="module")
def good_library(tmp_path_factory) -> str:
    from tasks.definition import ContainerRef, MappingEntry, ObjectFilter, TaskDefinition

    lib = TaskLibrary(tmp_path_factory.mktemp("lib") / "tasks.yaml")
    lib.add(TaskDefinition("sort", "partition", ObjectFilter("block"), "in", "color", ("shape",), "color",
                           mapping=(MappingEntry("color", "red", ContainerRef("box", "brown")),), taught_objects=4))
    lib.add(TaskDefinition("stack", "stack", ObjectFilter("block"), "on", order="largest_bottom", taught_objects=3))
    return lib.to_yaml()


def test_malformed_files_are_refused_in_one_line_without_crash_or_hang(tmp_path, good_library):
    rng = random.Random(SEED)
    results: dict[str, dict[str, str]] = {"scene": {}, "tasks": {}, "rgbd": {}, "wav": {}}
    t0 = time.perf_counter()
    for name, data in _scene_cases(rng):
        p = tmp_path / f"scene_{name}.yaml"
        p.write_bytes(data)
        results["scene"][name] = _run(lambda p=p: load_scene(p))
    for name, data in _task_cases(rng, good_library):
        p = tmp_path / f"tasks_{name}.yaml"
        p.write_bytes(data)
        results["tasks"][name] = _run(lambda p=p: TaskLibrary.load(p, builtins={}))
    rgbd_dir = tmp_path / "rgbd"
    rgbd_dir.mkdir()
    for name, args in _rgbd_cases(rng, rgbd_dir):
        results["rgbd"][name] = _run(lambda a=args: read_rgbd(*a))
    wav_dir = tmp_path / "wav"
    wav_dir.mkdir()
    for name, path in _wav_cases(rng, wav_dir):
        results["wav"][name] = _run(lambda p=path: read_wav(p))
    elapsed = time.perf_counter() - t0
    flat = {f"{k}/{n}": r for k, d in results.items() for n, r in d.items()}
    counts = {s: sum(r.startswith(s) for r in flat.values()) for s in ("refused", "accepted", "crashed", "hung")}
    print(f"malformed suite: tried {len(flat)} ({ {k: len(v) for k, v in results.items()} }), {counts}, {elapsed:.1f} s")
    bad = {k: r for k, r in flat.items() if r.startswith(("crashed", "hung"))}
    assert not bad
    assert len(flat) >= 300
    # every case is malformed except truncations that stay valid (a scene or library cut at a line
    # end, a WAV cut inside its samples: read_wav keeps the samples that are there)
    accepted = [k for k, r in flat.items() if r == "accepted"]
    assert all(k.startswith(("scene/trunc", "tasks/trunc", "scene/mut", "wav/junk")) for k in accepted), accepted
    assert elapsed < 60
