"""How ArtiBrain finds the target part in a camera's picture (``ArtiBrainConfig.segmenter``)."""

from __future__ import annotations

from artibench.envs.part_view import capture_region, link_segmentation_id, object_segmentation_ids


def _sim_segmenter(obs: dict, env, link, camera: str, whole_object: bool) -> dict:
    """The simulator's segmentation: the part's link (or, ablated, every link of the object)."""
    ids = object_segmentation_ids(env) if whole_object else {link_segmentation_id(env, link.name)}
    return {**capture_region(obs, env, ids, camera), "segmentation_ids": sorted(ids)}


#: segmenter name → fn(obs, env, part link, camera, whole_object) → {crop, cloud, segmentation_ids}
SEGMENTERS = {"sim": _sim_segmenter}
