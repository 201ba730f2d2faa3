"""On a CUDA GPU (marker ``gpu``): ``generate --render-backend gpu`` renders there, with the same CPU
physics, and stores the CPU renderer's episodes: the same frames, states and actions, and pictures
that differ only by what two rasterisers make of the same shaders."""

import pytest
import sapien
import torch
from lerobot.datasets.lerobot_dataset import LeRobotDataset

from artibench.datasets.features import image_key
from artibench.datasets.root import DataRoot
from artibench.datasets.sidecar import read_sidecar
from artibench.pipelines.generate import GenerateConfig, generate
from tests.conftest import N_POINTS


def _sapien_renders_on_cuda() -> bool:
    try:
        sapien.Device("cuda")
    except RuntimeError:
        return False
    return True


pytestmark = [pytest.mark.gpu,
              pytest.mark.skipif(not _sapien_renders_on_cuda(), reason="needs a CUDA GPU that SAPIEN renders on")]

NAME = "quickstart/open_drawer"


def test_generation_renders_on_the_gpu_and_stores_the_cpu_renderers_episodes(generated, tmp_path):
    cpu_home, cpu = generated
    home = tmp_path / "gpu"
    gpu = generate(GenerateConfig(episodes=2, home=home, n_points=N_POINTS, progress=False, render_backend="gpu"))
    assert (gpu.succeeded, gpu.stored_episodes, gpu.frames) == (cpu.succeeded, cpu.stored_episodes, cpu.frames)
    with DataRoot(home).catalog(read_only=True) as c:
        rows = c.episodes(NAME)
    assert {read_sidecar(home / r.sidecar_path).metadata["renderer"] for r in rows} == {"sapien_cuda"}
    a = LeRobotDataset("artibench/quickstart__open_drawer", root=cpu.dataset_path)
    b = LeRobotDataset("artibench/quickstart__open_drawer", root=gpu.dataset_path)
    assert len(a) == len(b) > 0
    for i in range(0, len(a), 20):
        fa, fb = a[i], b[i]
        # physics runs on the CPU either way and the expert reads the state: the same motion
        assert torch.equal(fa["observation.state"], fb["observation.state"]) and torch.equal(fa["action"], fb["action"])
        for cam in ("front", "wrist"):
            key = image_key(cam)
            assert fa[key].shape == fb[key].shape
            assert float((fa[key] - fb[key]).abs().mean()) < 0.04, (i, cam)  # within 10 of 255, on average
