"""A trained checkpoint drives the simulator closed-loop through `predict_action`."""

import json

import numpy as np
import pytest

from artibench.datasets.tasks import get_task
from artibench.envs.factory import make_env
from artibench.pipelines.rollout import RolloutConfig, oracle_affordance, rollout
from artibench.pipelines.train import TrainConfig, train


@pytest.fixture(scope="module")
def checkpoint(generated, tmp_path_factory):
    import shutil

    src, _ = generated
    home = tmp_path_factory.mktemp("rollout") / "home"
    shutil.copytree(src, home, symlinks=True)
    s = train(TrainConfig(preset="tiny", steps=3, batch_size=4, run_id="r", num_workers=0, home=home,
                          progress=False, wandb_mode="disabled"))
    return s.run_dir


def test_rollout_runs_the_policy_closed_loop(checkpoint):
    s = rollout(RolloutConfig(checkpoint=checkpoint, episodes=1, max_steps=8, progress=False))
    (row,) = s.episodes
    assert row["seed"] == 100_000 and row["frames"] == 8  # 8 actions: two chunks of n_action_steps = 4
    assert row["success"] is False and row["failure_reason"] == "predicate_false_at_end"
    lines = [json.loads(ln) for ln in s.results_path.read_text().splitlines()]
    assert lines[0]["seed"] == 100_000 and lines[0]["affordance"] == "oracle"
    assert "0/1" in s.render()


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
        RolloutConfig(checkpoint=".", affordance="memory")
    with pytest.raises(ValueError, match="unknown task .nope."):
        RolloutConfig(checkpoint=".", task="nope")
