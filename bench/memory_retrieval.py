"""Memory retrieval latency: MemoryBank.query (exact, resident snapshot; and ranked in DuckDB SQL)
vs numpy brute force over the same matrix, and the optional HNSW index.

    python bench/memory_retrieval.py [--sizes 10000 100000 1000000] [--queries 30] [--dim 81]
                                     [--data random|clustered] [--hnsw-max 100000]

Rows are synthetic vectors, half in each bucket; each query asks the top 5 of one bucket.
``random``: unit Gaussian vectors (no structure, the hard case for HNSW); ``clustered``: 1 000
centres with noise, as real embeddings group by instance and part. Per size: p50/p95 of the exact
default (``index="exact"``), of ``index="sql"`` and of numpy (matrix-vector product + argpartition
over a contiguous copy of the bucket's matrix), taken in turn per query; the snapshot's load time
and size; the first query after one insert (the snapshot reloads); then, up to ``--hnsw-max``
rows, the HNSW index's build time, latency and recall@5.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np
import pyarrow as pa

from artibench.datasets.catalog import Catalog
from artibench.memory_store import resident
from artibench.memory_store.bank import MemoryBank, MemoryEntry


def fill(cat: Catalog, emb: np.ndarray) -> None:
    n, d = emb.shape
    lists = pa.FixedSizeListArray.from_arrays(pa.array(emb.ravel()), d).cast(pa.list_(pa.float32()))
    table = pa.table({"embedding": lists})
    cat.con.register("bench_emb", table)
    cat.con.execute(f"""
        INSERT INTO affordance_memory
        SELECT 'u' || lpad(i::VARCHAR, 8, '0'), 'e', 'd', 't', 'v' || (i % 50), 'o', 'c', 'p',
               CASE WHEN i % 2 = 0 THEN 'prismatic' ELSE 'revolute' END,
               [0, 0, 0]::FLOAT[3], [0, 0, 0]::FLOAT[3], [[0, 0, 0]]::FLOAT[3][], 'a', 'b',
               e.embedding, {d}, 'bench', '1', now(), 'r', 'demo'
        FROM (SELECT range AS i FROM range({n})) t POSITIONAL JOIN bench_emb e
    """)
    cat.touch_memory()  # a raw write: say that the memory changed, as MemoryBank does
    cat.con.unregister("bench_emb")


def pct(xs: list[float]) -> tuple[float, float]:
    return float(np.percentile(xs, 50)), float(np.percentile(xs, 95))


def vectors(rng: np.random.Generator, n: int, dim: int, data: str) -> np.ndarray:
    if data == "clustered":
        centres = rng.standard_normal((1000, dim)).astype(np.float32)
        emb = centres[rng.integers(0, 1000, n)] + 0.35 * rng.standard_normal((n, dim)).astype(np.float32)
    else:
        emb = rng.standard_normal((n, dim)).astype(np.float32)
    return emb / np.linalg.norm(emb, axis=1, keepdims=True)


def timed(fn) -> tuple[float, object]:
    t = time.perf_counter()
    out = fn()
    return (time.perf_counter() - t) * 1e3, out


def measure(rng: np.random.Generator, n: int, args: argparse.Namespace) -> str:
    """One table row for ``n`` rows."""
    emb = vectors(rng, n, args.dim, args.data)
    with tempfile.TemporaryDirectory() as d, Catalog(Path(d) / "c.duckdb") as cat:
        t = time.perf_counter()
        fill(cat, emb)
        build = time.perf_counter() - t
        bank = MemoryBank(cat)
        bucket = np.ascontiguousarray(emb[0::2])  # the prismatic rows, in uid order
        queries = vectors(rng, args.queries, args.dim, args.data)
        load_ms, _ = timed(lambda: bank.query(queries[0], "bench", "1", "prismatic", 5))  # loads the snapshot
        snap_mb = max(s.nbytes for s in resident._CACHE.values()) / 2**20
        bank.query(queries[0], "bench", "1", "prismatic", 5, index="sql")  # warm-up
        ddb, sql, npy, agree, agree_sql = [], [], [], 0, 0
        exact = {}
        for i, q in enumerate(queries):  # exact and numpy in turn, then SQL apart (its scan evicts caches)
            ms, hits = timed(lambda q=q: bank.query(q, "bench", "1", "prismatic", 5))
            ddb.append(ms)

            def numpy_top(q=q):
                sims = bucket @ (q / np.linalg.norm(q))
                top = np.argpartition(-sims, 5)[:5]
                return top[np.argsort(-sims[top])]
            ms, top = timed(numpy_top)
            npy.append(ms)
            agree += [h.entry.uid for h in hits] == [f"u{2 * j:08d}" for j in top]
            exact[i] = [h.entry.uid for h in hits]
        for i, q in enumerate(queries):
            ms, sql_hits = timed(lambda q=q: bank.query(q, "bench", "1", "prismatic", 5, index="sql"))
            sql.append(ms)
            agree_sql += [h.entry.uid for h in sql_hits] == exact[i]
        bank.insert(MemoryEntry(
            uid="v-grown", source_episode="e", dataset="d", task="t", variation="v0", object="o", category="c",
            part="p", articulation="prismatic", contact_point_world=[0, 0, 0], contact_point_part=[0, 0, 0],
            trajectory=[[0, 0, 0]], crop_ref="a", cloud_ref="b", embedding=queries[0].tolist(), embedder="bench",
            embedder_version="1", source_run="r"))
        grown_ms, hits = timed(lambda: bank.query(queries[0], "bench", "1", "prismatic", 5))  # reloads
        assert hits[0].entry.uid == "v-grown", "a query after an insert must see it"
        hnsw_cells = "skipped | – | –"
        if n <= args.hnsw_max:
            hnsw_build, _ = timed(lambda: bank.query(queries[0], "bench", "1", "prismatic", 5, index="hnsw"))
            hnsw, recall = [], 0
            for i, q in enumerate(queries):
                ms, hits = timed(lambda q=q: bank.query(q, "bench", "1", "prismatic", 5, index="hnsw"))
                hnsw.append(ms)
                recall += len({h.entry.uid for h in hits} & set(exact[i]))
            h50, h95 = pct(hnsw)
            hnsw_cells = f"{hnsw_build / 1e3:.0f} | {h50:.1f} / {h95:.1f} | {recall / (5 * args.queries):.2f}"
    (d50, d95), (n50, n95), (s50, s95) = pct(ddb), pct(npy), pct(sql)
    return (f"| {n:,} | {d50:.2f} / {d95:.2f} | {n50:.2f} / {n95:.2f} | {d50 / n50:.2f} | {s50:.1f} / {s95:.1f} | "
            f"{s50 / n50:.1f} | {agree}/{args.queries}, {agree_sql}/{args.queries} | {load_ms / 1e3:.2f} / "
            f"{snap_mb:.0f} | {grown_ms / 1e3:.2f} | {hnsw_cells} |  (rows inserted in {build:.1f} s)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[10_000, 100_000, 1_000_000])
    ap.add_argument("--queries", type=int, default=30)
    ap.add_argument("--dim", type=int, default=81)  # crop_geom@1
    ap.add_argument("--data", choices=["random", "clustered"], default="random")
    ap.add_argument("--hnsw-max", type=int, default=100_000, help="skip HNSW above this many rows (build cost)")
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    print(f"data: {args.data}, dim {args.dim}, {args.queries} queries, top-5 of half the rows")
    print("| rows | exact p50 / p95 (ms) | numpy p50 / p95 (ms) | exact ÷ numpy | SQL p50 / p95 (ms) | SQL ÷ numpy | "
          "same top-5 (exact = numpy, SQL = exact) | snapshot load (s) / MB | after an insert (s) | HNSW build (s) | "
          "HNSW p50 / p95 (ms) | HNSW recall@5 |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for n in args.sizes:
        print(measure(rng, n, args), flush=True)

if __name__ == "__main__":
    main()
