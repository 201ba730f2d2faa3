"""Memory retrieval latency: DuckDB exact search (MemoryBank.query) vs numpy over the same matrix.

    python bench/memory_retrieval.py [--sizes 10000 100000 1000000] [--queries 30] [--dim 81]

Rows are synthetic unit vectors, half in each bucket; each query asks the top 5 of one bucket.
Prints p50/p95 per size for both and their ratio, then the same for the optional HNSW index
(DuckDB vss) with its build time and recall@5 against exact search.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np
import pyarrow as pa

from artibench.datasets.catalog import Catalog
from artibench.memory_store.bank import MemoryBank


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
    cat.con.unregister("bench_emb")


def pct(xs: list[float]) -> tuple[float, float]:
    return float(np.percentile(xs, 50)), float(np.percentile(xs, 95))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[10_000, 100_000, 1_000_000])
    ap.add_argument("--queries", type=int, default=30)
    ap.add_argument("--dim", type=int, default=81)  # crop_geom@1
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    print("| rows | exact p50 / p95 (ms) | numpy p50 / p95 (ms) | exact ÷ numpy | same top-5 | "
          "HNSW build (s) | HNSW p50 / p95 (ms) | HNSW ÷ numpy | HNSW recall@5 |")
    print("|---|---|---|---|---|---|---|---|---|")
    for n in args.sizes:
        emb = rng.standard_normal((n, args.dim)).astype(np.float32)
        emb /= np.linalg.norm(emb, axis=1, keepdims=True)
        with tempfile.TemporaryDirectory() as d, Catalog(Path(d) / "c.duckdb") as cat:
            t = time.perf_counter()
            fill(cat, emb)
            build = time.perf_counter() - t
            bank = MemoryBank(cat)
            bucket = emb[0::2]  # the prismatic rows, in uid order
            queries = rng.standard_normal((args.queries, args.dim)).astype(np.float32)
            bank.query(queries[0], "bench", "1", "prismatic", 5)  # warm-up
            ddb, npy, agree = [], [], 0
            for q in queries:
                t = time.perf_counter()
                hits = bank.query(q, "bench", "1", "prismatic", 5)
                ddb.append((time.perf_counter() - t) * 1e3)
                t = time.perf_counter()
                sims = bucket @ (q / np.linalg.norm(q))
                top = np.argpartition(-sims, 5)[:5]
                top = top[np.argsort(-sims[top])]
                npy.append((time.perf_counter() - t) * 1e3)
                agree += [h.entry.uid for h in hits] == [f"u{2 * i:08d}" for i in top]
            exact = {tuple(q): [h.entry.uid for h in bank.query(q, "bench", "1", "prismatic", 5)] for q in queries}
            t = time.perf_counter()
            bank.query(queries[0], "bench", "1", "prismatic", 5, index="hnsw")  # builds the index
            hnsw_build = time.perf_counter() - t
            hnsw, recall = [], 0
            for q in queries:
                t = time.perf_counter()
                hits = bank.query(q, "bench", "1", "prismatic", 5, index="hnsw")
                hnsw.append((time.perf_counter() - t) * 1e3)
                recall += len({h.entry.uid for h in hits} & set(exact[tuple(q)]))
        (d50, d95), (n50, n95), (h50, h95) = pct(ddb), pct(npy), pct(hnsw)
        print(f"| {n:,} | {d50:.1f} / {d95:.1f} | {n50:.1f} / {n95:.1f} | {d50 / n50:.1f} | {agree}/{args.queries} | "
              f"{hnsw_build:.0f} | {h50:.1f} / {h95:.1f} | {h50 / n50:.1f} | {recall / (5 * args.queries):.2f} |  "
              f"(rows inserted in {build:.1f} s)")


if __name__ == "__main__":
    main()
