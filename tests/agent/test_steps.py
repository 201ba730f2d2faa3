"""ArtiBrain's per-step runners: retrieval of memory entries that did the step's primitive."""

from types import SimpleNamespace

import numpy as np

from artibench.agent.steps import retrieve_for_primitive
from artibench.datasets.catalog import Catalog
from artibench.memory_store.bank import MemoryBank, MemoryEntry


def _entry(uid: str, task: str, emb, run: str = "r", origin: str = "demo") -> MemoryEntry:
    return MemoryEntry(
        uid=uid, source_episode=uid, dataset="d", task=task, variation=f"{task}/x/door", object="x", category="oven",
        part="door", articulation="revolute", contact_point_world=[0.1, 0.2, 0.3], contact_point_part=[0.04, 0, 0],
        trajectory=[[0.1, 0.2, 0.3], [0.0, 0.2, 0.3]], crop_ref="s.mcap#/part/crop", cloud_ref="s.mcap#/part/cloud",
        embedding=list(np.asarray(emb, dtype=np.float32) / np.linalg.norm(emb)), embedder="e",
        embedder_version="1", source_run=run, origin=origin)


def test_an_open_step_finds_opening_entries_behind_many_nearer_closing_ones(tmp_path):
    cat = Catalog(tmp_path / "c.duckdb")
    bank = MemoryBank(cat)
    for i in range(30):  # 30 closing entries all nearer the query than the 2 opening ones
        bank.insert(_entry(f"close{i:02d}", "close_fridge", [1.0, 0.01 * i, 0.0]))
    bank.insert(_entry("open_a", "open_oven", [0.2, 1.0, 0.0]))
    bank.insert(_entry("open_b", "open_oven", [0.1, 1.0, 0.0]))
    embedder = SimpleNamespace(name="e", version="1")
    primitive_of = {"close_fridge": "close", "open_oven": "open"}.get
    q = np.array([1.0, 0.0, 0.0])
    assert len(bank.query(q, "e", "1", "revolute", 12)) == 12  # the fixed 4·k window: all closing
    hits = retrieve_for_primitive(bank, q, embedder, "revolute", "open", primitive_of, k=3)
    assert [h.entry.uid for h in hits] == ["open_a", "open_b"]  # the whole bucket searched, 2 remain
    closing = retrieve_for_primitive(bank, q, embedder, "revolute", "close", primitive_of, k=3)
    assert [h.entry.uid for h in closing] == ["close00", "close01", "close02"]
    cat.close()


def test_a_run_retrieves_the_demonstrations_and_its_own_rollouts_only(tmp_path):
    cat = Catalog(tmp_path / "c.duckdb")
    bank = MemoryBank(cat)
    bank.insert(_entry("demo", "open_oven", [0.5, 1.0, 0.0]))
    bank.insert(_entry("theirs", "open_oven", [1.0, 0.0, 0.0], run="other-eval", origin="rollout"))
    bank.insert(_entry("mine", "open_oven", [1.0, 0.1, 0.0], run="this-eval", origin="rollout"))
    embedder, q = SimpleNamespace(name="e", version="1"), np.array([1.0, 0.0, 0.0])
    uids = [h.entry.uid for h in retrieve_for_primitive(bank, q, embedder, "revolute", "open", lambda t: "open", 3,
                                                        run="this-eval")]
    assert uids == ["mine", "demo"]  # another evaluation's growth, though nearest, is not drawn on
    everything = retrieve_for_primitive(bank, q, embedder, "revolute", "open", lambda t: "open", 3)
    assert [h.entry.uid for h in everything] == ["theirs", "mine", "demo"]
    cat.close()


def test_every_motion_the_cli_accepts_has_its_runners():
    from artibench.agent.registry import MOTIONS
    from artibench.agent.steps import RUNNERS

    assert set(MOTIONS) == set(RUNNERS)
    assert all(set(r) == {"open", "close", "pick", "place"} for r in RUNNERS.values())
