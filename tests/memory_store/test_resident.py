"""The resident exact search: the same hits as DuckDB's ranking, and never a stale memory."""

import numpy as np
import pytest

from artibench.datasets.catalog import Catalog
from artibench.memory_store import resident, revision
from artibench.memory_store.bank import MemoryBank
from tests.memory_store.test_bank import _entry


def _uids(hits):
    return [h.entry.uid for h in hits]


def test_exact_and_sql_rankings_agree_with_filters_and_ties(bank):
    rng = np.random.default_rng(3)
    vectors = rng.standard_normal((120, 8))
    vectors[60:70] = vectors[5]  # ten exact ties with row 5: the order among them is by uid
    for i, v in enumerate(vectors):
        bank.insert(_entry(f"u{(i * 37) % 120:03d}", v, variation=f"v{i % 4}", obj=f"o{i % 3}",
                           category=("drawer_cabinet", "desk")[i % 2]))
    queries = [*rng.standard_normal((6, 8)), vectors[5]]
    cases = [{}, {"exclude_variation": "v1"}, {"exclude_object": "o2", "category": "desk"},
             {"exclude_uid": "u037"}, {"exclude_category": "drawer_cabinet"}, {"task": "t"}, {"task": "none"},
             {"exclude_variation": "not-there"}]
    for q in queries:
        for kw in cases:
            for k in (1, 5, 15):
                exact = bank.query(q, "e", "1", "prismatic", k=k, **kw)
                sql = bank.query(q, "e", "1", "prismatic", k=k, index="sql", **kw)
                assert _uids(exact) == _uids(sql), (kw, k)
                np.testing.assert_allclose([h.similarity for h in exact], [h.similarity for h in sql], atol=1e-5)
    tied = bank.query(vectors[5], "e", "1", "prismatic", k=11)
    assert _uids(tied) == sorted(_uids(tied))  # all eleven have similarity 1: uid order
    assert bank.query(vectors[0], "e", "1", "prismatic", k=500, task="none") == []


def test_entries_from_the_snapshot_equal_the_stored_rows(bank):
    bank.insert(_entry("a", [0.3, 0.4, 0.5]))
    (hit,) = bank.query([0.3, 0.4, 0.5], "e", "1", "prismatic", k=1)
    stored = bank.get("a")
    assert hit.entry == stored and hit.similarity == pytest.approx(1.0, abs=1e-6)


def test_every_write_is_seen_by_the_next_query(bank):
    bank.insert(_entry("a", [1, 0.5]))
    assert _uids(bank.query([1, 0], "e", "1", "prismatic")) == ["a"]  # snapshot cached now
    bank.insert(_entry("b", [1, 0]))
    assert _uids(bank.query([1, 0], "e", "1", "prismatic")) == ["b", "a"]
    con = bank.con
    con.execute("BEGIN TRANSACTION")
    con.execute("DELETE FROM affordance_memory WHERE uid = 'b'")
    revision.touch(bank.catalog)
    con.execute("COMMIT")
    assert _uids(bank.query([1, 0], "e", "1", "prismatic")) == ["a"]


def test_a_write_by_another_connection_is_seen(tmp_path):
    path = tmp_path / "c.duckdb"
    with Catalog(path) as cat:
        MemoryBank(cat).insert(_entry("a", [1, 0.5]))
        assert _uids(MemoryBank(cat).query([1, 0], "e", "1", "prismatic")) == ["a"]
    with Catalog(path) as cat:  # as another process would, after the first closed
        MemoryBank(cat).insert(_entry("b", [1, 0]))
    with Catalog(path, read_only=True) as cat:
        assert _uids(MemoryBank(cat).query([1, 0], "e", "1", "prismatic")) == ["b", "a"]


def test_a_rolled_back_write_keeps_the_token_and_the_hits(bank):
    bank.insert(_entry("a", [1, 0]))
    token = revision.token(bank.catalog)
    bank.con.execute("BEGIN TRANSACTION")
    bank.con.execute("DELETE FROM affordance_memory")
    revision.touch(bank.catalog)
    bank.con.execute("ROLLBACK")
    assert revision.token(bank.catalog) == token
    assert _uids(bank.query([1, 0], "e", "1", "prismatic")) == ["a"]


def test_bad_dimensions_are_named(bank):
    bank.insert(_entry("a", [1, 0, 0]))
    with pytest.raises(ValueError, match="2 dimensions, the memory rows have 3"):
        bank.query([1, 0], "e", "1", "prismatic")
    bank.insert(_entry("b", [1, 0]))
    with pytest.raises(ValueError, match="mixed embedding dimensions 2..3.*reembed"):
        bank.query([1, 0, 0], "e", "1", "prismatic")


def test_empty_bucket_and_cache_bound(tmp_path):
    for i in range(resident.MAX_SNAPSHOTS + 2):
        with Catalog(tmp_path / f"c{i}.duckdb") as cat:
            bank = MemoryBank(cat)
            assert bank.query([1, 0], "e", "1", "revolute") == []
            bank.insert(_entry("a", [1, 0]))
            assert _uids(bank.query([1, 0], "e", "1", "prismatic")) == ["a"]
    assert len(resident._CACHE) <= resident.MAX_SNAPSHOTS


def test_unknown_index_is_named(bank):
    with pytest.raises(ValueError, match="index must be one of"):
        bank.query([1, 0], "e", "1", "prismatic", index="faiss")
