"""ArtiBrain closed-loop through `artibench eval`: every intermediate lands in the rollout's sidecar."""

import pytest

from artibench.agent.artibrain import ArtiBrainConfig
from artibench.agent.registry import ExpertAgentConfig
from artibench.datasets.root import DataRoot
from artibench.datasets.sidecar import read_sidecar
from artibench.memory_store.bank import MemoryBank, ingest
from artibench.memory_store.embedders import DEFAULT_EMBEDDER, make_embedder
from artibench.pipelines.evaluate import EvalConfig, evaluate

VARIATION = "open_drawer/drawer/middle"  # L1: a part no demonstration used


def run(trained, run_id, max_steps=16, levels=("L1",), only=(VARIATION,), motion="policy", **agent):
    """One artibrain episode; ``motion`` "policy" (not the default "approach"): ArtiDiffusion from frame 0;
    ``agent``: more of its settings."""
    home = trained.parent.parent
    s = evaluate(EvalConfig(agent=ArtiBrainConfig(checkpoint=trained, motion=motion, **agent), levels=levels,
                            seeds=1, episodes=1, only=only, max_steps=max_steps, run_id=run_id, home=home,
                            wandb_mode="disabled", progress=False))
    root = DataRoot(home)
    with root.catalog(read_only=True) as c:
        (rec,) = c.episodes(f"eval/{run_id}")
        memory = MemoryBank(c).count()
    return s, rec, read_sidecar(home / rec.sidecar_path), memory


@pytest.fixture(scope="module")
def full(trained):
    return run(trained, "ab")


def test_the_plan_retrieval_transfer_and_verdicts_are_logged(full):
    _, rec, side, _ = full
    plan = side.plan
    assert plan["controller"] == "artibrain" and plan["motion"] == "policy"
    assert plan["memory_run"] == "ab"  # retrieval sees the demonstrations and this run's rollouts only
    assert plan["reasoner"]["steps"][0] == {"primitive": "open", "target": "drawer", "part": "middle", "item": None,
                                            "success": {"predicate": "part_open", "part": "middle"}}
    (step,) = plan["steps"]  # a short-horizon task: one articulated step
    assert step["controller"] == "artidiffusion" and step["link"] == "drawer_1" and step["view"] in ("front", "wrist")
    assert len(step["retrieval"]) == 2 and step["retrieval"][0]["similarity"] >= step["retrieval"][1]["similarity"]
    assert [t["rank"] for t in step["transfer"]] == [0, 1] and all(t["fitness"] > 0 for t in step["transfer"])
    assert step["verdict"] == "unmet" and (step["start"], step["end"]) == (0, rec.frames - 1)
    assert [v["met"] for v in plan["verifier"]] == [False, False]  # a 3-step policy does not open it
    assert {"reason_ms", "retrieve_ms", "transfer_ms", "geo_ms", "policy_ms"} <= set(plan["timing"])
    names = [e.name for e in side.events]
    assert names.count("verify") == 2 and names.count("retry") == 1
    assert side.affordance["source_entry"] == step["retrieval"][1]["entry"]  # the retry used the next entry
    assert not rec.success and rec.failure_reason == "step_failed:open"


def test_a_failed_episode_does_not_grow_the_memory(full, trained):
    s, _, _, memory = full
    assert s.memory_added == 0 and memory == 2  # the two demonstrations only


def test_ablations_change_what_the_agent_sees(trained):
    _, _, side, _ = run(trained, "ab-seg", ablate=("segmentation",))
    assert len(side.plan["steps"][0]["segmentation_ids"]) > 1 and side.plan["ablate"] == ["segmentation"]
    _, _, side, _ = run(trained, "ab-rsn", ablate=("reasoner",))
    assert "reasoner" not in side.plan and side.plan["steps"][0]["part"] in ("top", "middle", "bottom")
    with pytest.raises(TypeError, match="ablate"):  # the expert has no such setting
        ExpertAgentConfig(ablate=("reasoner",))
    with pytest.raises(ValueError, match="retries < k"):
        ArtiBrainConfig(k=1, retries=1)


def test_verified_rollout_successes_join_the_memory_as_rollouts(tmp_path):
    home = tmp_path / "home"
    s = evaluate(EvalConfig(levels=("L1",), seeds=1, episodes=1, only=("close_drawer/drawer/middle",),
                            run_id="exp", home=home, wandb_mode="disabled", progress=False))
    root = DataRoot(home)
    with root.catalog() as c:
        records = c.episodes("eval/exp")
        added = ingest(c, root, records, make_embedder(DEFAULT_EMBEDDER))
        assert added == [r.uid for r in records if r.success]
        rows = c.query("SELECT origin, source_run FROM affordance_memory")
        assert ingest(c, root, records, make_embedder(DEFAULT_EMBEDDER)) == []  # never twice
    assert s.table.cell("L1", "expert").successes == len(added)
    assert rows == [("rollout", "exp")] * len(added)


def test_the_approach_motion_brings_the_hand_to_the_transferred_grasp_before_the_policy(trained):
    import numpy as np
    import pyarrow.parquet as pq

    # L0, the training drawer of the quickstart demos the memory holds
    _, rec, side, _ = run(trained, "ab-appr", max_steps=120, motion="approach", levels=("L0",),
                          only=("open_drawer/drawer/top@L0",))
    plan = side.plan
    assert plan["motion"] == "approach"
    (step,) = plan["steps"]
    first = step["approach"][0]
    assert "skipped" not in first and first["frames"] > 10
    assert plan["phases"]["open top: approach 1"] == 0
    assert plan["phases"]["open top: policy 1"] == first["frames"]
    # the keyframe of the attempt the sidecar's affordance is from (the last), for the memory entry it may become
    assert plan["keyframes"]["pre_grasp"] == step["approach"][-1]["pre_grasp"] != first["pre_grasp"]
    assert [a["rank"] for a in step["approach"]] == [t["rank"] for t in step["transfer"]]  # every attempt
    assert first["to"] == "grasp"
    # the hand passes the transferred pre-grasp, then is on its way in to the grasp where the policy
    # takes over (as in the demos the arm lags its targets there, a few cm, while the hand closes)
    home = trained.parent.parent
    (path,) = (home / "datasets" / "eval" / "ab-appr" / "data").rglob("*.parquet")
    hand = np.stack(pq.read_table(path).column("observation.state").to_numpy(zero_copy_only=False))[:, 9:12]
    pre, grasp = np.asarray(first["pre_grasp"][:3]), np.asarray(first["grasp"][:3])
    assert np.linalg.norm(hand[: first["frames"]] - pre, axis=1).min() < 0.03
    assert np.linalg.norm(hand[first["frames"]] - grasp) < np.linalg.norm(pre - grasp) - 0.02



def test_the_trajectory_motion_follows_the_transferred_trajectory_without_the_policy(trained):
    # L0, the training drawer of the quickstart demos; every retrieved entry is transferred and the
    # ones that register best are kept (--rerank 2)
    _, rec, side, _ = run(trained, "ab-traj", max_steps=200, motion="trajectory", levels=("L0",),
                          only=("open_drawer/drawer/top@L0",), rerank=2)
    plan = side.plan
    assert plan["motion"] == "trajectory"
    (step,) = plan["steps"]
    first = step["approach"][0]
    assert "skipped" not in first and first["to"] == "grasp"
    traj = first["trajectory"]
    assert traj["points"] > 5 and traj["reached"] > 0.5 and traj["frames"] > traj["points"]
    assert plan["phases"]["open top: trajectory 1"] == first["frames"]
    assert not any(": policy" in name for name in plan["phases"])  # the policy never acted
    assert plan["timing"]["policy_ms"] == 0.0
    # the candidates ranked by registration, then the best ones kept in order of fitness
    ranked = step["rerank"]
    assert {r["entry"] for r in step["retrieval"]} <= {r["entry"] for r in ranked}
    fitness = {r["entry"]: r["fitness"] for r in ranked}
    kept = [fitness[r["entry"]] for r in step["retrieval"]]
    assert kept == sorted(kept, reverse=True) and kept[0] == max(fitness.values())
    # the drawer is pulled open by the transferred trajectory: verified, as the episode's outcome
    assert rec.success, rec.failure_reason
    assert plan["verifier"][0]["met"] and plan["verifier"][0]["open_fraction"] >= 0.5
