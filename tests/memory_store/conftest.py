"""A memory bank on a fresh catalog, for the tests of this package."""

import pytest

from artibench.datasets.catalog import Catalog
from artibench.memory_store.bank import MemoryBank


@pytest.fixture
def bank(tmp_path):
    cat = Catalog(tmp_path / "c.duckdb")
    yield MemoryBank(cat)
    cat.close()
