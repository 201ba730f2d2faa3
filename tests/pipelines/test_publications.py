"""The publishing room's repository: what ``publish`` records, read back, across a schema upgrade."""

import duckdb
import pytest

from artibench.datasets.catalog import SCHEMA_VERSION, Catalog
from artibench.datasets.migrations import MIGRATIONS
from artibench.pipelines import publications


def test_a_v7_catalogs_publications_survive_the_rebuild_that_admits_models(tmp_path):
    path = tmp_path / "v7.duckdb"
    con = duckdb.connect(str(path))
    con.execute("CREATE TABLE schema_version (version INTEGER, applied_at TIMESTAMP)")
    for v, sql in enumerate(MIGRATIONS[:7]):
        con.execute(sql)
        con.execute("INSERT INTO schema_version VALUES (?, now())", [v + 1])
    con.execute("INSERT INTO publications VALUES ('o/d', 'http://hub', 'dataset', 'q/d', 'v1', 'abc', 'v3.0', 3, 10, "
                "'s', '0.1', now())")
    with pytest.raises(duckdb.ConstraintException):  # v7 refuses a model publication
        con.execute("INSERT INTO publications VALUES ('o/m', 'http://hub', 'model', 'r', 'step-3', 'def', NULL, 3, "
                    "10, 's', '0.1', now())")
    con.close()
    with Catalog(path) as c:
        assert c.schema_version() == SCHEMA_VERSION == 8
        assert [(p["repo_id"], p["kind"]) for p in publications.of(c)] == [("o/d", "dataset")]
        publications.record(c, {"repo_id": "o/m", "endpoint": "http://hub", "kind": "model", "source": "r",
                                 "source_version": "step-3", "commit_oid": "def", "tag": None, "files": 3,
                                 "bytes": 10, "card_sha256": "s", "code_version": "0.1"})
        assert sorted(p["kind"] for p in publications.of(c)) == ["dataset", "model"]
