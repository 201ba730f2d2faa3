"""The generated dataset is a real LeRobot v3.0 dataset: the stock loader reads it back exactly."""

import duckdb
import numpy as np
import pytest
from lerobot.datasets.lerobot_dataset import LeRobotDataset

from artibench.datasets import features as F
from artibench.datasets.root import DataRoot
from artibench.datasets.sidecar import read_sidecar
from artibench.datasets.tasks import get_task
from artibench.envs.factory import make_env
from artibench.envs.registry import EXPERTS
from tests.conftest import N_POINTS


@pytest.fixture(scope="module")
def loaded(generated):
    home, _ = generated
    root = DataRoot(home)
    with root.catalog(read_only=True) as c:
        records = [r for r in c.episodes("quickstart/open_drawer") if r.episode_index is not None]
    ds = LeRobotDataset("artibench/quickstart__open_drawer", root=home / "datasets/quickstart/open_drawer")
    return root, records, ds


def _episode(ds, index):
    lo = int(ds.meta.episodes["dataset_from_index"][index])
    hi = int(ds.meta.episodes["dataset_to_index"][index])
    return [ds[i] for i in range(lo, hi)]


def test_counts_match_the_catalog(loaded):
    _, records, ds = loaded
    assert ds.meta.info["codebase_version"] == "v3.0"
    assert ds.num_episodes == len(records) == 2
    assert ds.num_frames == sum(r.frames for r in records)
    assert [r.episode_index for r in records] == [0, 1]


def test_dtypes_and_shapes(loaded):
    _, _, ds = loaded
    item = ds[0]
    assert item[F.OBS_STATE].shape == (len(F.STATE_NAMES),)
    assert item[F.OBS_POINTCLOUD].shape == (N_POINTS * 6,)
    assert item[F.ACTION].shape == (8,)
    for cam in ("front", "wrist"):
        img = item[F.image_key(cam)]
        assert img.shape == (3, 128, 128) and img.dtype.is_floating_point
        assert 0.0 <= float(img.min()) and float(img.max()) <= 1.0 and float(img.std()) > 0.01
    assert item[F.VARIATION] == "open_drawer/drawer3/top" and item[F.LEVEL] == "L0"
    assert item["task"] in get_task("open_drawer").instructions
    cloud = F.unflatten_pointcloud(item[F.OBS_POINTCLOUD].numpy(), ds.features[F.OBS_POINTCLOUD])
    assert cloud.shape == (N_POINTS, 6) and cloud[:, 2].max() > 0.3  # the cabinet rises above the floor


def test_state_matches_the_sidecar_and_success_is_reached(loaded):
    root, records, ds = loaded
    rec = records[0]
    frames = _episode(ds, rec.episode_index)
    sidecar = read_sidecar(root.path / rec.sidecar_path)
    state = np.stack([f[F.OBS_STATE].numpy() for f in frames])
    np.testing.assert_allclose(state[:, :9], sidecar.qpos[:, :9], atol=1e-6)
    np.testing.assert_allclose(state[:, 9:], sidecar.tcp_pose, atol=1e-6)
    success = [bool(f[F.SUCCESS]) for f in frames]
    assert not success[0] and success[-1]
    assert any(e.name == "success" for e in sidecar.events)


def test_actions_and_first_frame_reproduce_from_the_seed(loaded):
    """Same seed, fresh simulator: the stored actions and first image are what the sim gives."""
    _, records, ds = loaded
    rec = records[1]
    frames = _episode(ds, rec.episode_index)
    spec = get_task("open_drawer")
    env = make_env(spec)
    obs, _ = env.reset(seed=rec.seed)
    expert = EXPERTS[spec.expert]()
    expert.reset(env.unwrapped)
    fresh = obs["sensor_data"]["front_camera"]["rgb"][0].numpy().astype(np.float32)
    env.close()
    stored_actions = np.stack([f[F.ACTION].numpy() for f in frames])
    np.testing.assert_allclose(stored_actions, expert.current_plan.actions, atol=1e-6)
    decoded = frames[0][F.image_key("front")].numpy().transpose(1, 2, 0) * 255.0
    assert np.abs(decoded - fresh).mean() < 8.0  # AV1 is lossy; a wrong frame differs by far more


def test_duckdb_reads_the_parquet_directly(loaded):
    root, records, ds = loaded
    pattern = str(root.path / "datasets/quickstart/open_drawer/data/*/*.parquet")
    n, eps = duckdb.sql(f"SELECT count(*), count(DISTINCT episode_index) FROM '{pattern}'").fetchall()[0]
    assert (n, eps) == (ds.num_frames, len(records))
