"""`artibench memory …`: query the affordance memory, run read-only SQL, re-embed, sync."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Literal

import duckdb
import tyro

from artibench.datasets.root import DataRoot, default_home
from artibench.memory_store.embedders import DEFAULT_EMBEDDER, make_embedder


def _bank():
    """The memory bank's module, imported by the verbs that use it: it brings SciPy and the sidecar's
    codecs, which `memory sql` does not need (``bench/cli_start.py``)."""
    from artibench.memory_store import bank

    return bank


def _root(home: Path | None) -> DataRoot:
    return DataRoot(Path(home) if home is not None else default_home())


@dataclass
class MemoryQueryConfig:
    """Top-k memory entries most similar to an episode's target part, in its bucket."""

    episode: str | None = None  # query episode uid (or unique prefix); or give --task and --variation
    task: str | None = None
    variation: str | None = None  # with --task: the newest successful episode of that variation
    k: int = 5
    exclude_variation: bool = False  # leave-one-out: skip entries of the query's own variation
    exclude_object: bool = False  # skip entries of the query's own object instance (L2-style)
    exclude_category: bool = False  # skip entries of the query's own category (L3-style)
    same_task: bool = False  # only entries of the query's task
    # exact: resident snapshot (default); sql: ranked by DuckDB (same hits); hnsw: DuckDB vss (artibench[hnsw])
    index: Literal["exact", "sql", "hnsw"] = "exact"
    embedder: str = DEFAULT_EMBEDDER
    embedder_path: Path | None = None  # local weights, for embedders that need them
    home: Path | None = None


def query_memory(cfg: MemoryQueryConfig) -> str:
    """The ranked hits as a table (similarity, uid, task, variation, object, part)."""
    root = _root(cfg.home)
    embedder = make_embedder(cfg.embedder, cfg.embedder_path)
    with root.catalog(read_only=True) as catalog:
        if cfg.episode:
            record = catalog.episode(cfg.episode)
        elif cfg.task and cfg.variation:
            hits = [r for r in catalog.episodes() if r.task == cfg.task and r.variation == cfg.variation and r.success]
            if not hits:
                raise KeyError(f"no successful episode of task {cfg.task!r}, variation {cfg.variation!r}")
            record = hits[-1]
        else:
            raise ValueError("give --episode, or --task with --variation")
        if record.articulation not in ("prismatic", "revolute"):
            raise ValueError(f"episode {record.uid} has no articulation bucket ({record.articulation!r})")
        crop, cloud, _ = _bank().load_part_view(root, record.sidecar_path)
        hits = _bank().MemoryBank(catalog).query(
            embedder.embed(crop, cloud), embedder.name, embedder.version, record.articulation, cfg.k,
            task=record.task if cfg.same_task else None, exclude_uid=record.uid,
            exclude_variation=record.variation if cfg.exclude_variation else None,
            exclude_object=record.instance if cfg.exclude_object else None,
            exclude_category=record.category if cfg.exclude_category else None, index=cfg.index,
        )
    lines = [f"query {record.uid}  {record.variation}  bucket {record.articulation}  embedder "
             f"{embedder.name}@{embedder.version}", f"{'similarity':>10}  {'uid':16}  variation  (object.part)"]
    lines += [f"{h.similarity:10.4f}  {h.entry.uid:16}  {h.entry.variation}  ({h.entry.object}.{h.entry.part})"
              for h in hits]
    if not hits:
        lines.append("(no entry matches)")
    return "\n".join(lines)


@dataclass
class MemorySqlConfig:
    """Read-only SQL over the catalog (episodes, affordance_memory, runs, datasets, the views)."""

    sql: tyro.conf.Positional[str]  # the statement, e.g. "SELECT * FROM memory_growth"
    home: Path | None = None


#: the statements ``memory sql`` runs: queries (SELECT, WITH, DESCRIBE, SHOW, SUMMARIZE, read-only PRAGMAs, which
#: DuckDB parses as SELECT) and EXPLAIN; a write, COPY, EXPORT, ATTACH, INSTALL/LOAD, SET or CALL is refused
QUERY_STATEMENTS = (duckdb.StatementType.SELECT, duckdb.StatementType.EXPLAIN)


def memory_sql(cfg: MemorySqlConfig) -> str:
    """Run the queries of ``cfg.sql`` on a read-only connection that may read files only under the
    data root's ``datasets/`` (the LeRobot parquet files); the last one's rows are returned.

    Raises:
        PermissionError: a statement that is not a query (named, before anything runs), or a file
            outside the datasets.
        ValueError: SQL that does not parse or fails.
    """
    try:
        statements = duckdb.extract_statements(cfg.sql)
    except duckdb.Error as exc:
        raise ValueError(f"SQL error: {exc}") from None
    if not statements:
        raise ValueError("memory sql: no statement given")
    for st in statements:
        if st.type not in QUERY_STATEMENTS:
            raise PermissionError(f"memory sql runs queries only; refused the {st.type.name} statement "
                                  f"{' '.join(st.query.split())[:80]!r}, and ran nothing")
    root = _root(cfg.home)
    datasets = root.path / "datasets"
    with root.catalog(read_only=True) as catalog:
        catalog.confine_to([datasets])
        try:
            for st in statements:
                rel = catalog.con.execute(st.query)
            rows = rel.fetchall()
            names = [d[0] for d in rel.description] if rel.description else []
        except duckdb.PermissionException as exc:
            raise PermissionError(f"memory sql reads files only under {datasets}/: "
                                  f"{str(exc).splitlines()[0]}") from None
        except duckdb.Error as exc:
            if "read-only" in str(exc).lower():
                raise PermissionError(f"memory sql is read-only; the statement was refused: {exc}") from None
            raise ValueError(f"SQL error: {exc}") from None
    out = ["\t".join(names)] + ["\t".join("" if v is None else str(v) for v in row) for row in rows]
    return "\n".join(out) + f"\n({len(rows)} rows)"


@dataclass
class MemoryReembedConfig:
    """Re-embed the whole memory with another embedder (one transaction)."""

    embedder: str = DEFAULT_EMBEDDER
    embedder_path: Path | None = None
    home: Path | None = None


def reembed_memory(cfg: MemoryReembedConfig) -> str:
    embedder = make_embedder(cfg.embedder, cfg.embedder_path)  # a missing path fails here, before any write
    root = _root(cfg.home)
    with root.catalog() as catalog:
        n = _bank().MemoryBank(catalog).reembed(root, embedder)
    return f"re-embedded {n} memory entries with {embedder.name}@{embedder.version} (dim {embedder.dim})"


@dataclass
class MemorySyncConfig:
    """Insert every committed successful articulated episode that memory lacks (idempotent)."""

    embedder: str = DEFAULT_EMBEDDER
    embedder_path: Path | None = None
    home: Path | None = None


def sync_memory(cfg: MemorySyncConfig) -> str:
    embedder = make_embedder(cfg.embedder, cfg.embedder_path)
    root = _root(cfg.home)
    with root.catalog() as catalog:
        added = _bank().ingest(catalog, root, catalog.episodes(), embedder)
        total = _bank().MemoryBank(catalog).count()
    return f"memory: +{len(added)} entries, {total} in all"


MemoryCommand = (
    Annotated[MemoryQueryConfig, tyro.conf.subcommand("query")]
    | Annotated[MemorySqlConfig, tyro.conf.subcommand("sql")]
    | Annotated[MemoryReembedConfig, tyro.conf.subcommand("reembed")]
    | Annotated[MemorySyncConfig, tyro.conf.subcommand("sync")]
)
MEMORY_ACTIONS = {MemoryQueryConfig: query_memory, MemorySqlConfig: memory_sql,
                  MemoryReembedConfig: reembed_memory, MemorySyncConfig: sync_memory}


def memory_cmd(cmd: Annotated[MemoryCommand, tyro.conf.arg(name="")]) -> str:
    """The affordance memory bank: query, sql (read-only), reembed, sync."""
    return MEMORY_ACTIONS[type(cmd)](cmd)
