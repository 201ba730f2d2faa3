"""Lighter visual meshes where the CPU rasteriser pays for detail no 128×128 camera shows.

lavapipe (SAPIEN's renderer without a GPU) costs time per triangle, and 425 k of the quickstart
scene's 581 k triangles are the wrist camera's mount (a detailed RealSense model). ``lighten_link``
swaps a link's visual meshes for quadric decimations (open3d) with the same pose, scale, material
and entity — hence the same segmentation id; collision shapes are untouched. What it changes in
the stored pictures is measured by ``bench/render_lean.py`` (docs/BENCHMARKS.md).

A decimation of the 425 k-triangle mount takes ≈ 3.6 s, so results are cached: in this process,
and on disk under ``cache_dir()`` (keyed by the sha256 of the source mesh and the target; written
to a temporary file and renamed, so a killed process never leaves half a file). Nothing is
downloaded; a cache that cannot be written is skipped.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import numpy as np
import sapien

MOUNT_TRIANGLES = 40_000  # the wrist camera mount's visual, decimated from 425 k

_MEMO: dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}


def cache_dir() -> Path:
    """``$ARTIBENCH_CACHE``, else ``$XDG_CACHE_HOME/artibench``, else ``~/.cache/artibench``."""
    if os.environ.get("ARTIBENCH_CACHE"):
        return Path(os.environ["ARTIBENCH_CACHE"])
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "artibench"


def decimated(vertices: np.ndarray, triangles: np.ndarray, target: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(vertices (V, 3) float32, triangles (T, 3) uint32, vertex normals (V, 3) float32) of a quadric
    decimation of the mesh to about ``target`` triangles (the mesh itself when it has fewer)."""
    vertices = np.ascontiguousarray(vertices, dtype=np.float32)
    triangles = np.ascontiguousarray(triangles, dtype=np.uint32)
    key = hashlib.sha256(vertices.tobytes() + triangles.tobytes() + str(target).encode()).hexdigest()[:24]
    if key in _MEMO:
        return _MEMO[key]
    path = cache_dir() / f"lean-mesh-{key}.npz"
    try:
        with np.load(path) as z:
            _MEMO[key] = (z["vertices"], z["triangles"], z["normals"])
            return _MEMO[key]
    except (OSError, KeyError, ValueError):
        pass
    import open3d as o3d

    mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(vertices.astype(np.float64)),
                                     o3d.utility.Vector3iVector(triangles.astype(np.int32)))
    if len(triangles) > target:
        mesh = mesh.simplify_quadric_decimation(int(target))
    mesh.compute_vertex_normals()
    out = (np.asarray(mesh.vertices, dtype=np.float32), np.asarray(mesh.triangles, dtype=np.uint32),
           np.asarray(mesh.vertex_normals, dtype=np.float32))
    _MEMO[key] = out
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
        with open(tmp, "wb") as f:
            np.savez(f, vertices=out[0], triangles=out[1], normals=out[2])
        os.replace(tmp, path)
    except OSError:
        pass  # a read-only cache: decimate again next time
    return out


def lighten_link(link, target: int) -> int:
    """Swap the visual meshes of ``link`` (a ManiSkill ``Link``, every sub-scene) for decimations to
    about ``target`` triangles in all; returns the triangles removed. Only untextured parts are
    decimated (their UVs would be lost); textured ones are kept as they are."""
    removed = 0
    for obj in link._objs if link is not None else []:
        body = obj.entity.find_component_by_type(sapien.render.RenderBodyComponent)
        if body is None:
            continue
        if not body.render_shapes or any(not isinstance(s, sapien.render.RenderShapeTriangleMesh)
                                         for s in body.render_shapes):
            continue  # primitives are cheap already
        parts = [p for s in body.render_shapes for p in s.parts]
        if any(p.material.base_color_texture is not None for p in parts):
            continue
        lean = sapien.render.RenderBodyComponent()
        for shape in body.render_shapes:
            for part in shape.parts:
                share = max(1, target * len(part.get_triangles()) // sum(len(p.get_triangles()) for p in parts))
                v, t, n = decimated(part.get_vertices(), part.get_triangles(), share)
                removed += len(part.get_triangles()) - len(t)
                new = sapien.render.RenderShapeTriangleMesh(v, t, n, np.zeros((len(v), 2), dtype=np.float32),
                                                            part.material)
                new.local_pose = shape.local_pose
                new.scale = shape.scale
                lean.attach(new)
        obj.entity.remove_component(body)
        obj.entity.add_component(lean)
    return removed
