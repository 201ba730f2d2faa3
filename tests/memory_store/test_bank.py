"""The memory bank on constructed data: ranking, buckets, filters, duplicates, atomicity."""

import subprocess
import sys
import textwrap

import numpy as np
import pytest

from artibench.datasets.catalog import Catalog
from artibench.memory_store.bank import DuplicateEntry, MemoryBank, MemoryEntry


def _entry(uid, emb, bucket="prismatic", variation="v", obj="drawer", category="drawer_cabinet", embedder="e"):
    return MemoryEntry(
        uid=uid, source_episode=uid, dataset="d", task="t", variation=variation, object=obj, category=category,
        part="top", articulation=bucket, contact_point_world=[0.1, 0.2, 0.3], contact_point_part=[0.04, 0, 0],
        trajectory=[[0.1, 0.2, 0.3], [0.0, 0.2, 0.3]], crop_ref="s.mcap#/part/crop", cloud_ref="s.mcap#/part/cloud",
        embedding=list(np.asarray(emb, dtype=np.float32) / np.linalg.norm(emb)), embedder=embedder,
        embedder_version="1", source_run="r",
    )


def test_ranking_follows_cosine_similarity(bank):
    q = np.array([1.0, 0.0, 0.0])
    for uid, v in [("far", [0, 1, 0]), ("near", [0.9, 0.1, 0]), ("mid", [0.6, 0.6, 0]), ("same", [1, 0, 0])]:
        bank.insert(_entry(uid, v))
    hits = bank.query(q, "e", "1", "prismatic", k=3)
    assert [h.entry.uid for h in hits] == ["same", "near", "mid"]
    assert hits[0].similarity == pytest.approx(1.0, abs=1e-6)
    assert hits[0].similarity > hits[1].similarity > hits[2].similarity


def test_buckets_embedders_and_exclusions_are_respected(bank):
    bank.insert(_entry("p1", [1, 0], variation="a"))
    bank.insert(_entry("p2", [1, 0.1], variation="b", obj="drawer2"))
    bank.insert(_entry("r1", [1, 0], bucket="revolute", category="oven", obj="oven3"))
    bank.insert(_entry("x1", [1, 0], embedder="other"))
    assert [h.entry.uid for h in bank.query([1, 0], "e", "1", "prismatic")] == ["p1", "p2"]
    assert [h.entry.uid for h in bank.query([1, 0], "e", "1", "revolute")] == ["r1"]
    assert [h.entry.uid for h in bank.query([1, 0], "e", "1", "prismatic", exclude_variation="a")] == ["p2"]
    assert [h.entry.uid for h in bank.query([1, 0], "e", "1", "prismatic", exclude_object="drawer2")] == ["p1"]
    assert bank.query([1, 0], "e", "1", "prismatic", exclude_category="drawer_cabinet") == []
    assert [h.entry.uid for h in bank.query([1, 0], "other", "1", "prismatic")] == ["x1"]


def test_round_trip_of_an_entry(bank):
    e = _entry("u", [0.3, 0.4, 0.5])
    bank.insert(e)
    back = bank.get("u")
    np.testing.assert_allclose(back.trajectory, e.trajectory, rtol=1e-6)
    assert back.contact_point_part == pytest.approx([0.04, 0, 0])
    assert back.inserted_at is not None and back.origin == "demo"


def test_duplicate_insert_is_refused_and_changes_nothing(bank):
    bank.insert(_entry("u", [1, 0]))
    with pytest.raises(DuplicateEntry, match="'u'"):
        bank.insert(_entry("u", [0, 1]))
    assert bank.count() == 1 and bank.get("u").embedding == pytest.approx([1, 0])


def test_a_killed_transaction_leaves_no_row(tmp_path):
    path = tmp_path / "c.duckdb"
    Catalog(path).close()
    script = textwrap.dedent(f"""
        import os, sys
        from artibench.datasets.catalog import Catalog
        cat = Catalog({str(path)!r})
        cat.con.execute("BEGIN TRANSACTION")
        cat.con.execute("INSERT INTO affordance_memory SELECT * FROM (SELECT 'ghost', 'e', 'd', 't', 'v', 'o',"
                        " 'c', 'p', 'prismatic', [0,0,0]::FLOAT[3], [0,0,0]::FLOAT[3], [[0,0,0]]::FLOAT[3][], 'a',"
                        " 'b', [1.0]::FLOAT[], 1, 'e', '1', now(), 'r', 'demo')")
        os.kill(os.getpid(), 9)  # killed before COMMIT
    """)
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True)
    assert proc.returncode == -9
    with Catalog(path) as cat:
        assert MemoryBank(cat).count() == 0


def test_invalid_entries_name_the_field():
    with pytest.raises(ValueError, match="articulation"):
        _entry("u", [1, 0], bucket="spiral")


def test_hnsw_index_agrees_with_exact_search(bank):
    rng = np.random.default_rng(0)
    for i in range(300):
        bank.insert(_entry(f"u{i:03d}", rng.standard_normal(16), variation=f"v{i % 3}"))
    for q in rng.standard_normal((5, 16)):
        exact = [h.entry.uid for h in bank.query(q, "e", "1", "prismatic", k=3)]
        approx = [h.entry.uid for h in bank.query(q, "e", "1", "prismatic", k=3, index="hnsw")]
        assert approx == exact
        filtered = bank.query(q, "e", "1", "prismatic", k=3, index="hnsw", exclude_variation="v0")
        assert filtered and all(h.entry.variation != "v0" for h in filtered)
