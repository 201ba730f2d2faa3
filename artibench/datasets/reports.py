"""The catalog's report views (``success_by_level``, ``success_by_task``, ``memory_growth``) as tables:
what ``artibench stats`` prints and plots."""

from __future__ import annotations

#: report name → its query over the catalog's views
REPORTS = {
    "by_level": "SELECT * FROM success_by_level ORDER BY source, level",
    "by_task": "SELECT * FROM success_by_task ORDER BY source, task, level",
    # bucket size after each run, runs in the order they first added an entry
    "growth": "SELECT bucket, source_run, max(bucket_size) AS size, min(inserted_at) AS first "
              "FROM memory_growth GROUP BY bucket, source_run ORDER BY first",
    "buckets": "SELECT bucket, max(bucket_size) AS entries, count(DISTINCT source_run) AS runs "
               "FROM memory_growth GROUP BY bucket ORDER BY bucket",
}


def report(catalog, name: str) -> tuple[list[str], list[tuple]]:
    """(column names, rows) of report ``name`` from an open catalog."""
    rel = catalog.con.execute(REPORTS[name])
    rows = rel.fetchall()
    return [d[0] for d in rel.description], rows
