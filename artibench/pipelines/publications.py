"""The publishing room's table, ``publications``: every statement on it.

``publish`` records where each dataset, results document or policy went (``record``), and reads the
earlier publications of a source back (``of``) to name the training dataset's repo in a model card
and the results' dataset in a results card. Each function takes an open
``datasets.catalog.Catalog``; the catalog core owns the connection, the lock and the migrations that
create the table.
"""

from __future__ import annotations

from artibench.datasets.catalog import Catalog

#: the columns a publication row gives (``published_at`` is set when it is recorded)
COLUMNS = ("repo_id", "endpoint", "kind", "source", "source_version", "commit_oid", "tag", "files", "bytes",
           "card_sha256", "code_version")


def record(catalog: Catalog, row: dict) -> None:
    """Record (or replace) where ``row['source']`` was published; ``row`` has every one of ``COLUMNS``."""
    catalog.con.execute(f"INSERT OR REPLACE INTO publications ({', '.join(COLUMNS)}, published_at) "
                        f"VALUES ({', '.join('?' for _ in COLUMNS)}, now())", [row[c] for c in COLUMNS])


def of(catalog: Catalog, source: str | None = None) -> list[dict]:
    """Publications, newest first: all of them, or those of one source (a dataset name, ``results/<run>``
    or a training run)."""
    sql = "SELECT * FROM publications" + (" WHERE source = ?" if source else "") + " ORDER BY published_at DESC"
    cur = catalog.con.execute(sql, [source] if source else [])
    names = [d[0] for d in cur.description]
    return [dict(zip(names, row, strict=True)) for row in cur.fetchall()]
