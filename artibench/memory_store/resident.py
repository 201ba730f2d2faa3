"""Exact retrieval over a resident snapshot of one bucket's rows (``MemoryBank.query``'s default).

Why not rank in SQL: every DuckDB statement costs ≈ 0.2 ms to plan and run, and reading a
``FLOAT[]`` column costs ≈ 0.1 µs per value, so ranking 50 000 rows in SQL is 8-14× a numpy
matrix product over the same matrix (``bench/memory_retrieval.py``; the SQL ranking stays
available as ``index="sql"``). DuckDB remains the only store of the memory:

1. one SELECT per (catalog, embedder, version, bucket) exports the rows through Arrow, sorted by
   uid: the embeddings as one (n, D) float32 matrix, the other columns as an Arrow table;
2. a query reuses the snapshot while the catalog's memory revision token is the one it was read
   at (the token is replaced in the transaction of every change to ``affordance_memory``). The
   token is read only when this handle has not verified the snapshot since the last in-process
   change (``revision.generation``): DuckDB lets no other process write while a handle is
   open, so repeated queries cost no database round trip (≈ 0.3 ms each, as much as the ranking);
3. a query scores all rows with one matrix-vector product over the unit-scaled rows (cosine),
   applies its filters as masks over integer codes, and keeps the top ``k`` ordered by similarity
   then uid, the order of the SQL ranking.

Snapshots are kept in a small LRU (``MAX_SNAPSHOTS``); a snapshot holds its rows' Arrow table plus
4·D bytes per row for the scaled matrix (``Snapshot.nbytes``).
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass, field

import duckdb
import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from artibench.datasets.catalog import Catalog
from artibench.memory_store import revision

MAX_SNAPSHOTS = 4
FILTER_COLUMNS = ("uid", "task", "variation", "object", "category")


@dataclass
class Snapshot:
    """The rows of one (embedder, version, bucket), sorted by uid, as of revision ``token``.

    Attributes:
        token: the catalog's memory revision the rows were read at.
        table: every column of the rows (Arrow, n rows), the stored embeddings as they are.
        matrix: (n, D) float32, the embeddings scaled to unit norm (a zero vector stays zero).
        uids: (n,) the uids, ascending.
    """

    token: str
    table: pa.Table
    matrix: np.ndarray
    uids: np.ndarray
    verified: set[tuple[int, int]] = field(default_factory=set, repr=False)
    _codes: dict[str, tuple[dict[str, int], np.ndarray]] = field(default_factory=dict, repr=False)
    _readers: list | None = field(default=None, repr=False)

    @property
    def nbytes(self) -> int:
        return int(self.table.nbytes + self.matrix.nbytes + self.uids.nbytes)

    @classmethod
    def load(cls, con: duckdb.DuckDBPyConnection, columns: list[str], embedder: str, version: str,
             bucket: str) -> Snapshot:
        """Read the rows of (embedder, version, bucket) and the revision token in one statement."""
        table = con.execute(
            f"SELECT {', '.join(columns)}, (SELECT token FROM memory_revision) AS _token "
            "FROM affordance_memory WHERE embedder = ? AND embedder_version = ? AND articulation = ? ORDER BY uid",
            [embedder, version, bucket]).to_arrow_table()
        if table.num_rows == 0:
            token = con.execute("SELECT token FROM memory_revision").fetchone()[0]
            return cls(token, table.select(columns), np.zeros((0, 0), np.float32), np.zeros(0, dtype=str))
        token = table["_token"][0].as_py()
        emb = table["embedding"].combine_chunks()
        lengths = pc.list_value_length(emb)
        lo, hi = pc.min_max(lengths).values()
        if lo.as_py() != hi.as_py():
            raise ValueError(f"memory rows of {embedder}@{version} in bucket {bucket!r} have mixed embedding "
                             f"dimensions {lo.as_py()}..{hi.as_py()}: re-embed the memory (artibench memory reembed)")
        # flatten() honours the slice offsets of the list array; the copy owns its memory
        matrix = emb.flatten().to_numpy(zero_copy_only=False).astype(np.float32).reshape(table.num_rows, -1)
        uids = np.asarray(table["uid"].to_numpy(zero_copy_only=False), dtype=str)
        perm = np.argsort(uids, kind="stable")  # code-point order = DuckDB's binary collation on UTF-8
        if not np.array_equal(perm, np.arange(len(perm))):
            table, matrix, uids = table.take(pa.array(perm)), matrix[perm], uids[perm]
        norms = np.linalg.norm(matrix, axis=1, keepdims=True)
        np.divide(matrix, norms, out=matrix, where=norms > 0)
        return cls(token, table.select(columns), matrix, uids)

    def _codes_of(self, column: str) -> tuple[dict[str, int], np.ndarray]:
        if column not in self._codes:
            enc = pc.dictionary_encode(self.table[column]).combine_chunks()
            lookup = {v: i for i, v in enumerate(enc.dictionary.to_pylist())}
            self._codes[column] = lookup, enc.indices.to_numpy(zero_copy_only=False)
        return self._codes[column]

    def mask(self, filters: list[tuple[str, str, str]]) -> np.ndarray | None:
        """Rows passing every ``(column, op, value)`` filter (op ``=`` or ``<>``); None when there are none."""
        if not filters:
            return None
        keep = np.ones(len(self.uids), dtype=bool)
        for column, op, value in filters:
            if column not in FILTER_COLUMNS or op not in ("=", "<>"):
                raise ValueError(f"unsupported memory filter {column} {op} {value!r}")
            if column == "uid":
                eq = np.zeros(len(self.uids), dtype=bool)
                pos = int(np.searchsorted(self.uids, value))
                if pos < len(self.uids) and self.uids[pos] == value:
                    eq[pos] = True
            else:
                lookup, codes = self._codes_of(column)
                code = lookup.get(value)
                eq = codes == code if code is not None else np.zeros(len(self.uids), dtype=bool)
            keep &= eq if op == "=" else ~eq
        return keep

    def search(self, query: np.ndarray, k: int, filters: list[tuple[str, str, str]]) -> list[tuple[int, float]]:
        """(row position, cosine similarity) of the best ``k`` rows passing ``filters``, best first, ties by uid."""
        if len(self.uids) == 0 or k <= 0:
            return []
        q = np.asarray(query, dtype=np.float32).ravel()
        if q.shape[0] != self.matrix.shape[1]:
            raise ValueError(f"the query embedding has {q.shape[0]} dimensions, the memory rows have "
                             f"{self.matrix.shape[1]}")
        qn = float(np.linalg.norm(q))
        sims = self.matrix @ (q / qn if qn > 0 else q)
        keep = self.mask(filters)
        if keep is not None:
            sims = np.where(keep, sims, -np.inf)
        n_valid = len(sims) if keep is None else int(keep.sum())
        k = min(k, n_valid)
        if k == 0:
            return []
        if k < len(sims):
            kth = np.partition(sims, len(sims) - k)[len(sims) - k]
            cand = np.flatnonzero(sims >= kth)  # every row tied with the k-th, so ties resolve by uid
        else:
            cand = np.flatnonzero(np.isfinite(sims))
        best = cand[np.lexsort((cand, -sims[cand]))][:k]
        return [(int(i), float(sims[i])) for i in best]

    def rows(self, positions: list[int]) -> list[dict]:
        """The rows at ``positions`` as dicts of every column."""
        if self._readers is None:
            self._readers = self._make_readers()
        return [{name: read(i) for name, read in self._readers} for i in positions]

    def _make_readers(self) -> list:
        """One ``position → Python value`` reader per column (built on the first ``rows`` call).

        Repetitive string columns (task, object, embedder, …) read through their dictionary codes,
        the rest as scalars of one record batch: a query's k rows cost ≈ 0.05 ms instead of the
        ≈ 0.15 ms of ``take`` + ``to_pylist``.
        """
        batches = self.table.combine_chunks().to_batches()
        if not batches:
            return []
        readers = []
        for name, col in zip(self.table.column_names, batches[0].columns, strict=True):
            if pa.types.is_string(col.type) and name != "uid":
                enc = pc.dictionary_encode(col)
                if len(enc.dictionary) <= max(1, len(col) // 4):
                    values, codes = enc.dictionary.to_pylist(), enc.indices.to_numpy(zero_copy_only=False)
                    readers.append((name, lambda i, v=values, c=codes: v[c[i]]))
                    continue
            if name == "uid":
                readers.append((name, lambda i: str(self.uids[i])))
            else:
                readers.append((name, lambda i, c=col: c[i].as_py()))
        return readers

_CACHE: OrderedDict[tuple, Snapshot] = OrderedDict()


def snapshot(catalog: Catalog, columns: list[str], embedder: str, version: str, bucket: str) -> Snapshot:
    """The current snapshot of (embedder, version, bucket) in ``catalog``.

    A cached snapshot is returned only while the catalog's revision token equals the one it was read at.
    """
    key = (catalog.key, embedder, version, bucket)
    generation = revision.generation(catalog)
    cached = _CACHE.get(key)
    if cached is not None:
        if generation not in cached.verified and revision.token(catalog) == cached.token:
            cached.verified.add(generation)
        if generation in cached.verified:
            _CACHE.move_to_end(key)
            return cached
        del _CACHE[key]
    snap = Snapshot.load(catalog.con, columns, embedder, version, bucket)
    snap.verified.add(generation)
    _CACHE[key] = snap
    while len(_CACHE) > MAX_SNAPSHOTS:
        _CACHE.popitem(last=False)
    return snap
