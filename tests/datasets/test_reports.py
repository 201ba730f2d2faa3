"""The catalog's report views as ``artibench stats`` reads them."""

from artibench.datasets.catalog import Catalog
from artibench.datasets.reports import REPORTS, report


def test_every_report_reads_on_a_new_catalog(tmp_path):
    with Catalog(tmp_path / "c.duckdb") as c:
        for name in REPORTS:
            columns, rows = report(c, name)
            assert columns and rows == [], name
        assert report(c, "buckets")[0] == ["bucket", "entries", "runs"]
