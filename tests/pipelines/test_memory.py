"""Memory on real demos: ingest at generate time, leave-one-out retrieval, SQL, views, stats."""

import shutil

import duckdb
import numpy as np
import pytest

from artibench.datasets.catalog import MIGRATIONS, SCHEMA_VERSION, Catalog
from artibench.datasets.root import DataRoot
from artibench.memory_store import revision
from artibench.memory_store.bank import MemoryBank
from artibench.pipelines.generate import GenerateConfig, generate
from artibench.pipelines.memory import (
    MemoryQueryConfig,
    MemoryReembedConfig,
    MemorySqlConfig,
    memory_sql,
    query_memory,
    reembed_memory,
)
from artibench.pipelines.stats import StatsConfig, stats
from tests.conftest import N_POINTS


@pytest.fixture(scope="module")
def two_cabinets(generated, tmp_path_factory):
    """The session's two quickstart demos (cabinet 'drawer') plus one demo of the other cabinet."""
    src, _ = generated
    home = tmp_path_factory.mktemp("mem") / "home"
    shutil.copytree(src, home, symlinks=True)
    generate(GenerateConfig(suite="artibench-s", split="train", episodes_per_variation=1,
                            only=("open_drawer2/drawer2/top",), home=home, n_points=N_POINTS, progress=False))
    return home


def test_generate_fills_memory_with_its_successes(two_cabinets):
    with DataRoot(two_cabinets).catalog(read_only=True) as c:
        bank = MemoryBank(c)
        eps = [r for r in c.episodes() if r.success]
        assert bank.count("prismatic") == len(eps) == 3 and bank.count("revolute") == 0
        entry = bank.get(eps[0].uid)
    assert entry.articulation == "prismatic" and entry.object in ("drawer", "drawer2") and entry.part == "top"
    assert entry.crop_ref.endswith(".mcap#/part/crop") and len(entry.trajectory) > 5
    # the handle stands off the drawer front along the part's +x: that is the contact in the part frame
    assert entry.contact_point_part[0] == pytest.approx(0.045, abs=0.01)


def test_leave_one_out_retrieves_the_other_cabinet(two_cabinets):
    with DataRoot(two_cabinets).catalog(read_only=True) as c:
        q = next(r for r in c.episodes("quickstart/open_drawer") if r.seed == 0)
    plain = query_memory(MemoryQueryConfig(episode=q.uid, home=two_cabinets)).splitlines()[2:]
    assert "open_drawer/drawer3/top" in plain[0]  # its own variation's other demo ranks first
    assert "drawer2" in plain[1]
    loo = query_memory(MemoryQueryConfig(episode=q.uid, exclude_object=True, home=two_cabinets)).splitlines()[2:]
    assert len(loo) == 1 and "(drawer2.top)" in loo[0]
    assert float(loo[0].split()[0]) > 0.5
    assert q.uid not in "\n".join(plain)  # the query never retrieves itself
    hnsw = query_memory(MemoryQueryConfig(episode=q.uid, index="hnsw", home=two_cabinets)).splitlines()[2:]
    assert [line.split()[1] for line in hnsw] == [line.split()[1] for line in plain]


def test_sql_is_read_only(two_cabinets):
    out = memory_sql(MemorySqlConfig("SELECT count(*) AS n FROM affordance_memory", home=two_cabinets))
    assert out.splitlines()[:2] == ["n", "3"]
    with pytest.raises(PermissionError, match="queries only; refused the DELETE statement"):
        memory_sql(MemorySqlConfig("DELETE FROM affordance_memory", home=two_cabinets))
    with DataRoot(two_cabinets).catalog(read_only=True) as c:
        assert MemoryBank(c).count() == 3


ESCAPES = {  # each an exfiltration or write path of a plain read-only connection (docs/MEMORY.md: memory sql)
    "a system file": ("SELECT * FROM read_text('/etc/passwd')", "reads files only under"),
    "a csv outside": ("SELECT * FROM read_csv('/etc/passwd')", "reads files only under"),
    "a home directory": ("SELECT * FROM glob('~/*')", "reads files only under"),
    "a path out of the datasets": ("SELECT * FROM read_text('{home}/datasets/../secret.txt')", "files only under"),
    "COPY": ("COPY episodes TO '{tmp}/out.csv'", "refused the COPY statement"),
    "EXPORT": ("EXPORT DATABASE '{tmp}/dump'", "refused the EXPORT statement"),
    "INSTALL": ("INSTALL httpfs", "refused the LOAD statement"),
    "LOAD": ("LOAD httpfs", "refused the LOAD statement"),
    "ATTACH": ("ATTACH '{tmp}/other.duckdb' AS o", "refused the ATTACH statement"),
    "SET": ("SET enable_external_access = true", "refused the SET statement"),
    "a write after a query": ("SELECT 1; CREATE TABLE t AS SELECT 1", "refused the CREATE statement"),
}


@pytest.mark.parametrize("case", list(ESCAPES))
def test_sql_cannot_leave_the_catalog_and_the_datasets(two_cabinets, tmp_path, case):
    sql, message = ESCAPES[case]
    (two_cabinets / "secret.txt").write_text("not for memory sql")  # in the data root, outside its datasets
    before = sorted(p.name for p in tmp_path.iterdir())
    with pytest.raises(PermissionError, match=message):
        memory_sql(MemorySqlConfig(sql.format(home=two_cabinets, tmp=tmp_path), home=two_cabinets))
    assert sorted(p.name for p in tmp_path.iterdir()) == before  # nothing written anywhere


def test_sql_reads_the_datasets_parquet_as_the_readme_shows(two_cabinets):
    """The README's query over the LeRobot parquet files, through the data root's datasets folder."""
    with DataRoot(two_cabinets).catalog(read_only=True) as c:
        ((name,),) = c.query("SELECT name FROM datasets LIMIT 1")
    files = f"'{two_cabinets}/datasets/{name}/data/*/*.parquet'"
    out = memory_sql(MemorySqlConfig(f"SELECT episode_index, count(*) FROM {files} GROUP BY 1 ORDER BY 1",
                                     home=two_cabinets)).splitlines()
    assert out[0] == "episode_index\tcount_star()" and len(out) > 2
    views = memory_sql(MemorySqlConfig("SELECT level, success_rate FROM success_by_level; SHOW TABLES",
                                       home=two_cabinets))
    assert "affordance_memory" in views


def test_views_match_their_definitions(two_cabinets):
    con = duckdb.connect(str(two_cabinets / "catalog.duckdb"), read_only=True)
    assert con.execute("SELECT episodes, successes, success_rate FROM success_by_level "
                       "WHERE source='demo' AND level='L0'").fetchall() == [(3, 3, 1.0)]
    tasks = dict(con.execute("SELECT task, episodes FROM success_by_task").fetchall())
    assert tasks == {"open_drawer": 2, "open_drawer2": 1}
    assert con.execute("SELECT count(*) FROM failures").fetchall() == [(0,)]
    sizes = [r[0] for r in con.execute("SELECT bucket_size FROM memory_growth ORDER BY inserted_at").fetchall()]
    assert sizes == [1, 2, 3]
    yields = con.execute("SELECT variation, attempts, yield FROM generation_yield ORDER BY variation").fetchall()
    assert yields == [("open_drawer/drawer3/top", 2, 1.0), ("open_drawer2/drawer2/top", 1, 1.0)]
    con.close()


def test_stats_prints_tables_and_writes_pngs(two_cabinets, tmp_path):
    text = stats(StatsConfig(home=two_cabinets, out=tmp_path))
    assert "success by level" in text and "prismatic" in text
    for name in ("success_by_level.png", "success_by_task.png", "memory_growth.png"):
        assert (tmp_path / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_reembed_with_a_missing_clip_path_changes_nothing(two_cabinets):
    with DataRoot(two_cabinets).catalog(read_only=True) as c:
        before = [e.embedding for e in (MemoryBank(c).get(r.uid) for r in c.episodes())]
    with pytest.raises(FileNotFoundError):
        reembed_memory(MemoryReembedConfig(embedder="clip", embedder_path=None, home=two_cabinets))
    assert reembed_memory(MemoryReembedConfig(home=two_cabinets)).startswith("re-embedded 3")
    with DataRoot(two_cabinets).catalog(read_only=True) as c:
        after = [e.embedding for e in (MemoryBank(c).get(r.uid) for r in c.episodes())]
    np.testing.assert_allclose(after, before, rtol=1e-6)  # the same deterministic embedder, the same vectors


def test_a_v1_catalog_is_upgraded_in_place(tmp_path):
    path = tmp_path / "old.duckdb"
    con = duckdb.connect(str(path))
    con.execute("CREATE TABLE schema_version (version INTEGER, applied_at TIMESTAMP)")
    con.execute(MIGRATIONS[0])
    con.execute("INSERT INTO schema_version VALUES (1, now())")
    con.execute("INSERT INTO runs VALUES ('r', 'generate', '{}', 'finished', now(), now())")
    con.close()
    with Catalog(path) as c:
        assert c.schema_version() == SCHEMA_VERSION == 8
        assert c.query("SELECT count(*) FROM publications") == [(0,)] == c.query("SELECT count(*) FROM pipeline_runs")
        assert c.query("SELECT run_id, path, metrics FROM runs") == [("r", "", "{}")]  # v3 columns, defaults
        assert c.query("SELECT count(*) FROM affordance_memory") == [(0,)]
        assert len(revision.token(c)) == 36  # v6: the memory's revision token (a uuid)
