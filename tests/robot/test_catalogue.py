"""Catalogue registries: every entry builds, renders and looks like what it is called."""
from __future__ import annotations

import itertools

import numpy as np
import pytest

from robot import geometry, materials, meshes, textures
from robot.catalogue import CONTAINERS, NAMES, build_geometry, random_size, resolve
from robot.sim.objects import spawn_object
from robot.errors import CatalogueError
from robot.kinect import Kinect

COMBOS = [(n, s) for n, o in NAMES.items() for s in o.shapes]


def test_registries_hold_the_paper_labels():
    assert sorted(NAMES) == ["apple", "bag", "banana", "block", "bottle", "bowl", "box", "bucket", "can", "cup",
                             "jar", "mug", "orange", "pear", "tape"]
    assert len(materials.COLORS) == 15 and "dark green" in materials.COLORS and "transparent" in materials.COLORS
    assert sorted(materials.SHAPES) == ["arch", "bag", "bowl", "circular", "cuboid", "cylinder", "ellipsoid",
                                        "rectangle", "triangular"]
    assert sorted(materials.MATERIALS) == ["ceramic", "fabric", "foam", "glass", "metal", "natural", "paper",
                                           "plastic", "wood"]
    assert set(CONTAINERS) == {"box", "bowl", "bucket"}
    assert set(NAMES["block"].shapes) >= {"cuboid", "triangular", "arch", "cylinder"}


def test_every_entry_refers_to_known_labels():
    used_shapes = set()
    for entry in NAMES.values():
        assert entry.default_material in materials.MATERIALS
        assert set(entry.typical_materials) <= set(materials.MATERIALS)
        assert set(entry.typical_colors) <= set(materials.COLORS)
        for shape, spec in entry.shapes.items():
            used_shapes.add(shape)
            assert shape in materials.SHAPES and spec.geometry in geometry.GEOMETRIES
            assert all(lo <= d <= hi for lo, d, hi in zip(spec.min_size, spec.default_size, spec.max_size))
    assert used_shapes == set(materials.SHAPES)        # every shape label is reachable
    for style in {m.texture for m in materials.MATERIALS.values()}:
        assert style in textures.TEXTURE_STYLES


@pytest.mark.parametrize("name,shape", COMBOS)
def test_geometry_matches_its_size(name, shape):
    size = NAMES[name].shapes[shape].default_size
    geo = build_geometry(name, shape, size)
    m = geo.visual
    assert m.indices.max() < len(m.vertices) and m.uvs.shape == (len(m.vertices), 2)
    assert np.allclose(np.linalg.norm(m.normals, axis=1), 1.0, atol=1e-6)
    ext = m.extent
    tall_extra = 0.025 if name in ("apple", "pear") else 0.0          # stems stick out
    assert abs(ext[0] - size[0]) <= 0.12 * size[0] + 1e-4, ext
    assert abs(ext[1] - size[1]) <= 0.12 * size[1] + 1e-4, ext
    assert -0.02 * size[2] <= ext[2] - size[2] <= tall_extra + 1e-4, ext
    assert abs(m.vertices[:, 2].min()) < 1e-3                          # bottom on z = 0
    assert (geo.floor is not None) == (geometry.GEOMETRIES[NAMES[name].shapes[shape].geometry]
                                       in (geometry.open_box, geometry.bowl, geometry.bucket, geometry.cup, geometry.mug))


def test_box_mesh_normals_point_outward():
    m = meshes.box(0.1, 0.2, 0.3)
    centre = np.array([0, 0, 0.15])
    tri = m.vertices[m.indices]
    face_n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    assert np.all(np.einsum("ij,ij->i", face_n, tri.mean(axis=1) - centre) > 0)
    assert np.all(np.einsum("ij,ij->i", m.normals, m.vertices - centre) > 0)


def test_revolved_cylinder_faces_outward():
    m = build_geometry("block", "cylinder", (0.05, 0.05, 0.05)).visual
    tri = m.vertices[m.indices]
    face_n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    out = np.einsum("ij,ij->i", face_n, tri.mean(axis=1) - np.array([0, 0, 0.025]))
    assert np.all(out > 0)


@pytest.mark.parametrize("batch", [0, 1])
def test_every_name_and_shape_builds_and_renders(world, batch):
    combos = COMBOS[batch::2]
    uids = {}
    for i, (name, shape) in enumerate(combos):
        x, y = -0.33 + 0.22 * (i % 4), 0.50 + 0.16 * (i // 4)
        uids[(name, shape)] = spawn_object(world, name, NAMES[name].typical_colors[0], shape=shape, position=(x, y, 0.001))
    world.settle(uids.values(), max_steps=1200)
    frame = Kinect(world).capture()
    for key, uid in uids.items():
        assert (frame.segmentation == uid).sum() >= 80, key


def test_all_colors_stay_distinguishable_after_shading(world):
    names = list(materials.COLORS)
    uids = {}
    for i, c in enumerate(names):
        x, y = -0.30 + 0.15 * (i % 5), 0.55 + 0.15 * (i // 5)
        uids[c] = spawn_object(world, "block", c, "plastic", "cuboid", (0.05, 0.05, 0.05), (x, y, 0.0))
    frame = Kinect(world).capture(noise=False)
    pts = frame.points_world()
    mean = {}
    for c, uid in uids.items():
        top = (frame.segmentation == uid) & (pts[..., 2] > 0.045)
        assert top.sum() > 50, c
        mean[c] = frame.rgb[top].astype(float).mean(axis=0)
    for a, b in itertools.combinations(names, 2):
        assert np.linalg.norm(mean[a] - mean[b]) > 18.0, (a, b, mean[a], mean[b])
    assert mean["silver"].mean() > mean["gray"].mean() + 25          # silver: brighter, metallic
    sat = {c: v.max() - v.min() for c, v in mean.items()}
    assert sat["transparent"] < 0.5 * sat["light blue"]


def test_textures_differ_per_material_and_are_deterministic():
    imgs = {m: textures.texture_image(m, "red").astype(float) for m in materials.MATERIALS}
    assert np.array_equal(textures.texture_image("wood", "red"), textures.texture_image("wood", "red"))
    for a, b in itertools.combinations(imgs, 2):
        assert np.abs(imgs[a] - imgs[b]).mean() > 3.0, (a, b)
    grey = {m: im.mean(axis=2) for m, im in imgs.items()}
    assert grey["wood"].std() > 8 and grey["fabric"].std() > 8 and grey["foam"].std() > 8
    assert grey["plastic"].std() < grey["wood"].std()
    glass = textures.texture_image("glass", "transparent").astype(float)
    assert (glass.max(axis=2) - glass.min(axis=2)).mean() < 25       # low saturation


def test_resolve_defaults_and_errors():
    entry, material, shape, size = resolve("tape", "white")
    assert (material, shape, size) == ("paper", "circular", NAMES["tape"].shapes["circular"].default_size)
    with pytest.raises(CatalogueError, match="unknown color 'purplish'.*known: red"):
        resolve("block", "purplish")
    _, _, shape, size = resolve("apple", "red", shape="triangular")      # unlisted shape: generic prism
    assert shape == "triangular" and size == NAMES["apple"].shapes["ellipsoid"].default_size
    assert build_geometry("apple", "circular", resolve("apple", "red", shape="circular")[3]).visual.extent[2] < 0.03
    with pytest.raises(CatalogueError, match="unknown shape 'blob'"):
        resolve("apple", "red", shape="blob")
    with pytest.raises(CatalogueError, match="unknown material 'steel'"):
        resolve("can", "red", material="steel")
    with pytest.raises(CatalogueError, match="size"):
        resolve("block", "red", size=(0.05, 0.05, 2.0))


def test_random_size_within_range_and_round_objects_stay_round():
    rng = np.random.default_rng(3)
    for name, shape in COMBOS:
        spec = NAMES[name].shapes[shape]
        s = random_size(name, shape, rng)
        assert all(lo - 1e-4 <= v <= hi + 1e-4 for lo, v, hi in zip(spec.min_size, s, spec.max_size)), (name, s)
    s = random_size("can", "cylinder", rng)
    assert s[0] == s[1]


def test_grid_faces_split_each_quad_into_two_triangles():
    from robot.meshes import _grid_faces

    faces = _grid_faces(2, 2)                      # a 2 x 3 vertex grid: two quads
    assert faces.tolist() == [[0, 1, 4], [0, 4, 3], [1, 2, 5], [1, 5, 4]]
    assert faces.dtype == np.int64 and _grid_faces(1, 5).shape == (0,)
