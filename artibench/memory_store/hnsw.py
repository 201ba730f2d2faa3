"""An optional HNSW index over one embedder's rows of one bucket (DuckDB ``vss``).

The extension comes from the ``duckdb-extension-vss`` package (extra ``artibench[hnsw]``), whose
version must equal DuckDB's; it is loaded from that package's folder, never downloaded. The index
lives in memory on a temporary ``FLOAT[D]`` copy of the rows (vss indexes fixed-size arrays, and
its on-disk persistence is experimental with no WAL recovery), so it is rebuilt per connection
and is never the only copy of anything.

The copy carries the filter columns and the exact vectors, so a query ranks and filters
``overfetch × k`` index candidates inside it and only the final ``k`` rows are read from the
catalog table.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import duckdb


def load_vss(con: duckdb.DuckDBPyConnection) -> None:
    """Load the vss extension shipped by ``duckdb-extension-vss`` for this DuckDB version."""
    try:
        import duckdb_extension_vss
    except ImportError as exc:
        raise ImportError("the HNSW index needs the vss extension: pip install 'artibench[hnsw]'") from exc
    path = Path(duckdb_extension_vss.__file__).parent / "extensions" / f"v{duckdb.__version__}" / "vss.duckdb_extension"
    if not path.is_file():
        have = sorted(p.name for p in (Path(duckdb_extension_vss.__file__).parent / "extensions").glob("v*"))
        raise ImportError(f"duckdb-extension-vss ships {have}, not v{duckdb.__version__}: install the matching version")
    con.execute(f"LOAD '{path}'")


class HnswIndex:
    """The index of (embedder, version, bucket) rows on ``con``. Build cost: seconds per 10k rows."""

    def __init__(self, con: duckdb.DuckDBPyConnection, embedder: str, embedder_version: str, bucket: str):
        load_vss(con)
        self.con = con
        tag = hashlib.sha1(f"{embedder}|{embedder_version}|{bucket}".encode()).hexdigest()[:10]
        self.table = f"hnsw_{tag}"
        row = con.execute("SELECT max(embedding_dim), min(embedding_dim), count(*) FROM affordance_memory "
                          "WHERE embedder = ? AND embedder_version = ? AND articulation = ?",
                          [embedder, embedder_version, bucket]).fetchall()[0]
        if not row[2]:
            raise ValueError(f"no memory rows of {embedder}@{embedder_version} in bucket {bucket!r} to index")
        if row[0] != row[1]:
            raise ValueError(f"rows of {embedder}@{embedder_version} have mixed dimensions {row[1]}..{row[0]}")
        self.dim, self.rows = int(row[0]), int(row[2])
        con.execute(f"CREATE OR REPLACE TEMP TABLE {self.table} AS SELECT uid, task, variation, object, category, "
                    f"embedding::FLOAT[{self.dim}] AS e FROM affordance_memory "
                    "WHERE embedder = ? AND embedder_version = ? AND articulation = ?",
                    [embedder, embedder_version, bucket])
        con.execute(f"CREATE INDEX {self.table}_idx ON {self.table} USING HNSW (e) WITH (metric = 'cosine')")

    def search(self, embedding: list[float], k: int, overfetch: int, where: list[str], args: list) -> list[tuple]:
        """(uid, similarity) of the best ``k`` of ``overfetch × k`` candidates passing ``where``."""
        # ef_search bounds the candidates the graph walk keeps; it must exceed what we over-fetch
        self.con.execute(f"SET hnsw_ef_search = {max(64, 2 * overfetch * k)}")
        conds = " AND ".join(where) if where else "TRUE"
        sql = (f"SELECT uid, array_cosine_similarity(e, ?::FLOAT[{self.dim}]) AS similarity FROM ("
               f"SELECT * FROM {self.table} ORDER BY array_cosine_distance(e, ?::FLOAT[{self.dim}]) LIMIT ?) "
               f"WHERE {conds} ORDER BY similarity DESC, uid LIMIT ?")
        return self.con.execute(sql, [embedding, embedding, int(overfetch * k), *args, int(k)]).fetchall()
