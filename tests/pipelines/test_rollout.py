"""A trained checkpoint drives the simulator closed-loop through `predict_action`; rollouts are stored."""

import json
import shutil
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from lerobot.datasets.lerobot_dataset import LeRobotDataset

from artibench.agent.controllers import oracle_affordance
from artibench.agent.registry import PolicyAgentConfig
from artibench.datasets import features as F
from artibench.datasets.lerobot_io import load_dataset
from artibench.datasets.root import DataRoot
from artibench.datasets.store import DatasetExistsError
from artibench.datasets.tasks import get_task
from artibench.envs.factory import make_env
from artibench.models.artidiffusion.configuration import CHOICES
from artibench.models.checkpoint import read_checkpoint_config
from artibench.models.tcp_actions import kinematics
from artibench.pipelines.rollout import RolloutConfig, rollout
from artibench.pipelines.train import TrainConfig, train
from tests.conftest import tree_digest


def test_rollout_runs_the_policy_closed_loop(trained):
    s = rollout(RolloutConfig(PolicyAgentConfig(trained), episodes=1, max_steps=8, progress=False))
    (row,) = s.episodes
    assert row["seed"] == 100_000 and row["frames"] == 8  # 8 actions: two chunks of n_action_steps = 4
    assert row["success"] is False and row["failure_reason"] == "predicate_false_at_end"
    lines = [json.loads(ln) for ln in s.results_path.read_text().splitlines()]
    assert lines[0]["seed"] == 100_000 and lines[0]["affordance"] == "oracle"
    assert "0/1" in s.render() and s.run_id in s.render()


@pytest.mark.parametrize("space, width", [("tcp", 17), ("delta", 8)])
def test_a_policy_in_another_action_space_stores_it_and_acts_through_joint_targets(home, space, width):
    """``--action-space tcp`` / ``delta``: the checkpoint describes its actions (17-wide hand poses,
    8-wide offsets), and a rollout sends the simulator joint targets (inverse kinematics of the
    predicted poses, offsets added to the joints) within the arm's limits."""
    run = train(TrainConfig(policy=replace(CHOICES["artidiffusion-tiny"], action_space=space), steps=2, batch_size=4,
                            run_id=space, num_workers=0, home=home, progress=False, wandb_mode="disabled")).run_dir
    doc = read_checkpoint_config(run)
    assert doc["model"]["action_space"] == space and len(doc["normalization"]["action_min"]) == width
    # the targets as converted (lead gain 1): the controller's lead may push a target past a limit
    s = rollout(RolloutConfig(PolicyAgentConfig(run, lead_gain=1.0), episodes=1, max_steps=8, progress=False))
    (row,) = s.episodes
    assert row["frames"] == 8
    actions = np.stack([f[F.ACTION].numpy() for f in load_dataset(s.dataset_path, "artibench/x")])
    assert actions.shape == (8, 8)
    lo, hi = kinematics()._limits[:7].T
    assert np.all((actions[:, :7] >= lo - 1e-6) & (actions[:, :7] <= hi + 1e-6))


def test_rollouts_are_stored_like_demonstrations(rolled_out):
    home, s = rolled_out
    root = DataRoot(home)
    with root.catalog(read_only=True) as c:
        (rec,) = c.episodes("rollouts/ro")
        (run,) = c.query("SELECT kind, status, metrics FROM runs WHERE run_id = 'ro'")
    assert rec.source == "rollout" and rec.run_id == "ro" and rec.seed == 0 and rec.episode_index == 0
    assert (rec.success, rec.failure_reason, rec.failed_step, rec.frames) == (False, "predicate_false_at_end", 7, 8)
    assert run[0] == "rollout" and run[1] == "finished" and json.loads(run[2])["episodes"] == 1
    ds = LeRobotDataset("artibench/rollouts__ro", root=s.dataset_path)  # the stock loader reads the failure
    assert ds.num_episodes == 1 and ds.num_frames == 8
    assert (home / rec.sidecar_path).is_file()


def test_an_existing_rollout_run_is_refused_and_resume_repeats_nothing(rolled_out, trained):
    home, _ = rolled_out
    before = tree_digest(home / "datasets")
    with pytest.raises(DatasetExistsError, match="rollout run 'ro' already exists"):
        rollout(RolloutConfig(PolicyAgentConfig(trained), episodes=1, seed_start=0, max_steps=8, run_id="ro",
                              progress=False))
    assert tree_digest(home / "datasets") == before
    s = rollout(RolloutConfig(PolicyAgentConfig(trained), episodes=1, seed_start=0, max_steps=8, run_id="ro",
                              resume=True, progress=False))
    assert [e["seed"] for e in s.episodes] == [0]
    assert tree_digest(home / "datasets") == before  # nothing re-run, nothing rewritten


def test_a_resume_with_other_settings_is_refused_by_name_before_anything_is_written(rolled_out, trained):
    """``ro`` ran DDIM, the default lead gain and 8 steps: a resume that would add episodes of
    another sampler, gain or horizon names each field with both values and writes nothing."""
    home, _ = rolled_out
    before = tree_digest(home)
    with pytest.raises(ValueError, match="other settings") as err:
        rollout(RolloutConfig(PolicyAgentConfig(trained, lead_gain=1.0), episodes=1, seed_start=1, max_steps=9,
                              run_id="ro", resume=True, sampler="ddpm", progress=False))
    for named in ("sampler (stored 'ddim', now 'ddpm')", "max_steps (stored 8, now 9)", "lead_gain", "new --run-id"):
        assert named in str(err.value)
    assert "affordance" not in str(err.value)  # the same value is not named
    assert tree_digest(home) == before


def test_a_resume_that_adds_seeds_counts_the_whole_run(trained, tmp_path):
    """The catalog run's metrics cover every episode of the run; the summary and its result lines,
    the seeds this call ran."""
    home = tmp_path / "home"
    shutil.copytree(trained.parent.parent, home, symlinks=True)
    run = home / "runs" / trained.name
    rollout(RolloutConfig(PolicyAgentConfig(run), episodes=1, seed_start=0, max_steps=4, run_id="grow", progress=False))
    s = rollout(RolloutConfig(PolicyAgentConfig(run), episodes=1, seed_start=1, max_steps=4, run_id="grow", resume=True,
                              progress=False))
    assert [e["seed"] for e in s.episodes] == [1]
    with DataRoot(home).catalog(read_only=True) as c:
        assert sorted(r.seed for r in c.episodes("rollouts/grow")) == [0, 1]
        (metrics,) = c.query("SELECT metrics FROM runs WHERE run_id = 'grow'")[0]
    assert json.loads(metrics)["episodes"] == 2


def test_oracle_affordance_is_the_experts_plan_for_the_scene():
    spec = get_task("open_drawer")
    env = make_env(spec, obs_mode="state_dict")
    try:
        env.reset(seed=3)
        a = oracle_affordance(spec)(env.unwrapped)
        env.reset(seed=4)
        b = oracle_affordance(spec)(env.unwrapped)
    finally:
        env.close()
    assert len(a["contact_point"]) == 3 and np.asarray(a["trajectory"]).shape[1] == 3
    assert not np.allclose(a["contact_point"], b["contact_point"])  # placement varies with the seed


def test_bad_rollout_config_is_named():
    with pytest.raises(ValueError, match="affordance='memory' is not one of"):
        RolloutConfig(PolicyAgentConfig(Path("."), affordance="memory"))
    with pytest.raises(ValueError, match="unknown task .nope."):
        RolloutConfig(PolicyAgentConfig(Path(".")), task="nope")
    with pytest.raises(ValueError, match="resume needs the run_id"):
        RolloutConfig(PolicyAgentConfig(Path(".")), resume=True)
    with pytest.raises(ValueError, match="RolloutConfig.render_backend 'opengl' is not one of"):
        RolloutConfig(PolicyAgentConfig(Path(".")), render_backend="opengl")
    with pytest.raises(ValueError, match="invalid dataset name"):
        RolloutConfig(PolicyAgentConfig(Path(".")), run_id="has space")
