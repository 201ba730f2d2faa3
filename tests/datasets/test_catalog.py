import duckdb
import pytest

from artibench.datasets.catalog import SCHEMA_VERSION, Catalog, CatalogError
from artibench.datasets.episode import EpisodeRecord, episode_uid


def _record(seed: int, dataset="s/train", index=0) -> EpisodeRecord:
    return EpisodeRecord(
        uid=episode_uid("E-v1", "v", seed, "demo"), dataset=dataset, task="open_drawer", instruction="open it",
        variation="v", level="L0", seed=seed, env_id="E-v1", env_kwargs="{}", source="demo", run_id="r",
        success=True, failure_reason=None, failed_step=None, predicate="prismatic_open@1", frames=10, fps=20,
        sidecar_path=f"datasets/{dataset}/sidecars/{seed}.mcap", sidecar_sha256="0" * 64,
        created_at="2026-01-01T00:00:00+00:00", episode_index=index,
    )


def test_new_catalog_has_the_current_schema(tmp_path):
    with Catalog(tmp_path / "c.duckdb") as c:
        assert c.schema_version() == SCHEMA_VERSION
        tables = {r[0] for r in c.query("SELECT table_name FROM information_schema.tables")}
    assert {"episodes", "datasets", "runs", "schema_version"} <= tables


def test_sync_replaces_a_datasets_rows_idempotently(tmp_path):
    with Catalog(tmp_path / "c.duckdb") as c:
        c.sync_dataset("s/train", "datasets/s/train", "v1", [_record(0, index=0), _record(1, index=1)])
        c.sync_dataset("s/other", "datasets/s/other", "v1", [_record(5, "s/other")])
        c.sync_dataset("s/train", "datasets/s/train", "v2", [_record(0, index=0), _record(1, index=1)])
        assert [r.seed for r in c.episodes("s/train")] == [0, 1]
        c.sync_dataset("s/train", "datasets/s/train", "v3", [_record(1, index=0)])
        assert [r.seed for r in c.episodes("s/train")] == [1]
        assert [r.seed for r in c.episodes("s/other")] == [5]
        assert c.query("SELECT episodes, frames, version FROM datasets WHERE name='s/train'") == [(1, 10, "v3")]


def test_episode_lookup_by_uid_and_prefix(tmp_path):
    rec = _record(3)
    with Catalog(tmp_path / "c.duckdb") as c:
        c.sync_dataset("s/train", "p", "v", [rec])
        assert c.episode(rec.uid).seed == 3
        assert c.episode(rec.uid[:8]).seed == 3
        with pytest.raises(KeyError, match="no episode with uid 'zzzzzz'"):
            c.episode("zzzzzz")


def test_read_only_refuses_writes(tmp_path):
    Catalog(tmp_path / "c.duckdb").close()
    with Catalog(tmp_path / "c.duckdb", read_only=True) as c:
        with pytest.raises(duckdb.Error):
            c.query("DELETE FROM episodes")
    with pytest.raises(CatalogError, match="catalog not found"):
        Catalog(tmp_path / "missing.duckdb", read_only=True)


def test_newer_schema_is_refused_with_a_clear_message(tmp_path):
    Catalog(tmp_path / "c.duckdb").close()
    con = duckdb.connect(str(tmp_path / "c.duckdb"))
    con.execute("INSERT INTO schema_version VALUES (99, now())")
    con.close()
    with pytest.raises(CatalogError, match="schema version 99"):
        Catalog(tmp_path / "c.duckdb")


def test_record_validation_names_the_field():
    with pytest.raises(ValueError, match="level"):
        EpisodeRecord(**{**_record(0).to_dict(), "level": "L9"})
    with pytest.raises(ValueError, match="source"):
        EpisodeRecord(**{**_record(0).to_dict(), "source": "dream"})
