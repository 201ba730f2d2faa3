"""The memory's revision: the ``memory_revision`` token and the in-process change count.

Every change to ``affordance_memory`` replaces the token in its own transaction (``touch``), so a
reader that kept a snapshot can tell whether it is still current (``resident.py``). DuckDB lets one
process write a file, or several read it, never both: while a handle is open the memory can change
only through this process, so (handle, generation) unchanged since a snapshot was verified means the
snapshot is current without asking the database.
"""

from __future__ import annotations

from artibench.datasets.catalog import Catalog

# in-process changes to each catalog's memory, by the catalog file's resolved path
_GENERATION: dict[str, int] = {}


def token(catalog: Catalog) -> str:
    """The token of the memory's current state (it changes with every write to ``affordance_memory``)."""
    return catalog.con.execute("SELECT token FROM memory_revision").fetchone()[0]


def touch(catalog: Catalog) -> None:
    """Mark ``affordance_memory`` changed. Call inside the transaction that changes it."""
    catalog.con.execute("UPDATE memory_revision SET token = uuid()::VARCHAR, changed_at = now()")
    _GENERATION[catalog.key] = _GENERATION.get(catalog.key, 0) + 1


def generation(catalog: Catalog) -> tuple[int, int]:
    """(this handle, in-process changes to this file's memory): equal values mean an unchanged memory."""
    return catalog.handle, _GENERATION.get(catalog.key, 0)
