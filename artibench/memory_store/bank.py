"""The Affordance Memory Bank: rows of ``affordance_memory`` in the catalog, and retrieval.

An entry is one verified articulated success: what was manipulated (task, variation, object,
part, articulation bucket), its affordance (contact point in the world and in the part's frame,
the end-effector trajectory after contact), references to the first-frame crop and part cloud in
the episode's sidecar (not copied per row), and an embedding of that view.

* Appending is one transaction per entry; a uid already present is refused (``DuplicateEntry``),
  so re-running an ingest never inserts twice.
* Retrieval is exact cosine similarity within one bucket and one embedder (name and version), with
  task/category filters and leave-one-out exclusions. ``index="exact"`` (default) ranks a resident
  snapshot of the rows that is reloaded whenever the memory changed (``resident.py``);
  ``index="sql"`` ranks in DuckDB (``list_cosine_similarity``), the same result, 8-14× slower;
  ``index="hnsw"`` is approximate (``hnsw.py``).
* Every change to the table replaces the catalog's memory revision token in its transaction.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import duckdb
import numpy as np
from scipy.spatial.transform import Rotation

from artibench.datasets.catalog import Catalog
from artibench.datasets.episode import EpisodeRecord
from artibench.datasets.root import DataRoot
from artibench.datasets.sidecar import read_sidecar
from artibench.memory_store import revision
from artibench.memory_store.embedders import Embedder
from artibench.memory_store.resident import snapshot

BUCKETS = ("prismatic", "revolute")
INDEXES = ("exact", "sql", "hnsw")
COLUMNS = ["uid", "source_episode", "dataset", "task", "variation", "object", "category", "part", "articulation",
           "contact_point_world", "contact_point_part", "trajectory", "crop_ref", "cloud_ref", "embedding",
           "embedding_dim", "embedder", "embedder_version", "inserted_at", "source_run", "origin"]


class DuplicateEntry(ValueError):
    """The uid is already in the memory bank."""


@dataclass
class MemoryEntry:
    """One row of ``affordance_memory`` (``inserted_at`` is set by the database)."""

    uid: str
    source_episode: str
    dataset: str
    task: str
    variation: str
    object: str
    category: str
    part: str
    articulation: str
    contact_point_world: list[float]
    contact_point_part: list[float]
    trajectory: list[list[float]]
    crop_ref: str
    cloud_ref: str
    embedding: list[float]
    embedder: str
    embedder_version: str
    source_run: str
    origin: str = "demo"
    inserted_at: object = None

    def __post_init__(self) -> None:
        if self.articulation not in BUCKETS:
            raise ValueError(f"MemoryEntry.articulation must be one of {BUCKETS}, got {self.articulation!r}")
        if self.origin not in ("demo", "rollout"):
            raise ValueError(f"MemoryEntry.origin must be demo or rollout, got {self.origin!r}")
        if len(self.contact_point_world) != 3 or len(self.contact_point_part) != 3:
            raise ValueError("MemoryEntry contact points must be 3-D")


@dataclass
class Hit:
    """A retrieved entry and its cosine similarity to the query."""

    similarity: float
    entry: MemoryEntry
    extra: dict = field(default_factory=dict)


def load_part_view(root: DataRoot, sidecar_path: str) -> tuple[np.ndarray, np.ndarray, dict]:
    """The first-frame crop, part cloud and affordance stored in an episode's sidecar."""
    sidecar = read_sidecar(root.path / sidecar_path)
    if sidecar.part_crop is None or sidecar.part_cloud is None:
        raise ValueError(f"{root.path / sidecar_path}: the sidecar holds no target-part view (/part/crop, /part/cloud)")
    return sidecar.part_crop, sidecar.part_cloud, sidecar.affordance


def entry_from_episode(root: DataRoot, record: EpisodeRecord, embedder: Embedder) -> MemoryEntry:
    """Build the memory entry of a stored, successful articulated episode.

    Raises:
        ValueError: the episode failed, is not articulated, or its sidecar lacks the part view.
    """
    if not record.success:
        raise ValueError(f"episode {record.uid} did not succeed: only verified successes enter memory")
    if record.articulation not in BUCKETS:
        raise ValueError(f"episode {record.uid}: articulation {record.articulation!r} is not a memory bucket")
    crop, cloud, aff = load_part_view(root, record.sidecar_path)
    contact = np.asarray(aff["contact_point"], dtype=np.float64)
    pose = np.asarray(aff["part_pose"], dtype=np.float64)  # x y z qw qx qy qz
    rot = Rotation.from_quat([pose[4], pose[5], pose[6], pose[3]])
    contact_part = rot.inv().apply(contact - pose[:3])
    return MemoryEntry(
        uid=record.uid, source_episode=record.uid, dataset=record.dataset, task=record.task,
        variation=record.variation, object=record.instance, category=record.category, part=record.part,
        articulation=record.articulation, contact_point_world=contact.tolist(),
        contact_point_part=contact_part.tolist(), trajectory=np.asarray(aff["trajectory"]).tolist(),
        crop_ref=f"{record.sidecar_path}#/part/crop", cloud_ref=f"{record.sidecar_path}#/part/cloud",
        embedding=embedder.embed(crop, cloud).tolist(), embedder=embedder.name,
        embedder_version=embedder.version, source_run=record.run_id,
        origin="demo" if record.source == "demo" else "rollout",
    )


class MemoryBank:
    """Operations on ``affordance_memory`` through an open catalog."""

    def __init__(self, catalog: Catalog):
        self.catalog = catalog
        self.con = catalog.con
        self._hnsw: dict[tuple[str, str, str], object] = {}

    def __contains__(self, uid: str) -> bool:
        return bool(self.con.execute("SELECT count(*) FROM affordance_memory WHERE uid = ?", [uid]).fetchall()[0][0])

    def insert(self, entry: MemoryEntry) -> None:
        """Append one entry in one transaction.

        Raises:
            DuplicateEntry: the uid is already present (nothing is written).
        """
        cols = [c for c in COLUMNS if c != "inserted_at"]
        values = [getattr(entry, c) if c != "embedding_dim" else len(entry.embedding) for c in cols]
        sql = (f"INSERT INTO affordance_memory ({', '.join(cols)}, inserted_at) "
               f"VALUES ({', '.join('?' for _ in cols)}, now())")
        self.con.execute("BEGIN TRANSACTION")
        try:
            self.con.execute(sql, values)
            revision.touch(self.catalog)
            self.con.execute("COMMIT")
        except duckdb.ConstraintException:
            self.con.execute("ROLLBACK")
            raise DuplicateEntry(f"memory entry {entry.uid!r} is already in the bank") from None
        except BaseException:
            self.con.execute("ROLLBACK")
            raise

    def demo_embeddings(self, dataset: str) -> list[tuple]:
        """(uid, embedder, version, embedding) of the dataset's demonstration entries, by uid."""
        return self.con.execute("SELECT uid, embedder, embedder_version, embedding FROM affordance_memory "
                                "WHERE dataset = ? AND origin = 'demo' ORDER BY uid", [dataset]).fetchall()

    def source_episodes(self) -> set[str]:
        """The episode uids the bank holds an entry of."""
        return {u for (u,) in self.con.execute("SELECT source_episode FROM affordance_memory").fetchall()}

    def remove_episodes(self, uids: list[str]) -> None:
        """Delete the entries of episodes ``uids`` in one transaction (``doctor``, for episodes it removed)."""
        if not uids:
            return
        self.con.execute("BEGIN TRANSACTION")
        try:
            self.con.execute(f"DELETE FROM affordance_memory WHERE source_episode IN ({', '.join('?' for _ in uids)})",
                             uids)
            revision.touch(self.catalog)
            self.con.execute("COMMIT")
        except BaseException:
            self.con.execute("ROLLBACK")
            raise

    def count(self, bucket: str | None = None) -> int:
        if bucket is None:
            return int(self.con.execute("SELECT count(*) FROM affordance_memory").fetchall()[0][0])
        return int(self.con.execute("SELECT count(*) FROM affordance_memory WHERE articulation = ?",
                                    [bucket]).fetchall()[0][0])

    def get(self, uid: str) -> MemoryEntry:
        rows = self.con.execute(f"SELECT {', '.join(COLUMNS)} FROM affordance_memory WHERE uid = ?", [uid]).fetchall()
        if not rows:
            raise KeyError(f"no memory entry {uid!r}")
        return _entry(rows[0])

    def query(self, embedding, embedder: str, embedder_version: str, bucket: str, k: int = 5, *,
              task: str | None = None, category: str | None = None, exclude_uid: str | None = None,
              exclude_variation: str | None = None, exclude_object: str | None = None,
              exclude_category: str | None = None, index: str = "exact", overfetch: int = 40) -> list[Hit]:
        """Top-``k`` entries of ``bucket`` by cosine similarity, most similar first (ties by uid).

        Only rows embedded by the same embedder name and version are compared. ``index``: ``exact``
        (a resident snapshot, see ``resident.py``), ``sql`` (ranked by DuckDB; same result) or
        ``hnsw`` (ranks ``overfetch × k`` approximate candidates, see ``hnsw.py``; the index is
        built on first use and kept for this bank's connection; overfetch 40 gave recall@5 0.93 on
        random and 1.00 on clustered vectors at 100 000 rows, 8 gave 0.57 and 0.86).
        """
        if index not in INDEXES:
            raise ValueError(f"index must be one of {INDEXES}, got {index!r}")
        if bucket not in BUCKETS:
            raise ValueError(f"bucket must be one of {BUCKETS}, got {bucket!r}")
        filters = [(col, op, value) for col, op, value in (
            ("task", "=", task), ("category", "=", category), ("uid", "<>", exclude_uid),
            ("variation", "<>", exclude_variation), ("object", "<>", exclude_object),
            ("category", "<>", exclude_category)) if value is not None]
        if index == "exact":
            snap = snapshot(self.catalog, COLUMNS, embedder, embedder_version, bucket)
            ranked = snap.search(np.asarray(embedding, dtype=np.float32), int(k), filters)
            rows = snap.rows([i for i, _ in ranked])
            return [Hit(sim, _entry(tuple(r[c] for c in COLUMNS))) for (_, sim), r in zip(ranked, rows, strict=True)]
        where, fargs = [f"{col} {op} ?" for col, op, _ in filters], [value for *_, value in filters]
        query = np.asarray(embedding, dtype=np.float32).tolist()
        if index == "hnsw":
            from artibench.memory_store.hnsw import HnswIndex

            key = (embedder, embedder_version, bucket)
            if key not in self._hnsw:
                self._hnsw[key] = HnswIndex(self.con, *key)
            ranked = self._hnsw[key].search(query, k, overfetch, where, fargs)
            if not ranked:
                return []
            sims = dict(ranked)
            rows = self.con.execute(f"SELECT {', '.join(COLUMNS)} FROM affordance_memory WHERE uid IN "
                                    f"({', '.join('?' for _ in sims)})", list(sims)).fetchall()
            hits = [Hit(sims[r[0]], _entry(r)) for r in rows]
            return sorted(hits, key=lambda h: (-h.similarity, h.entry.uid))
        where = ["embedder = ?", "embedder_version = ?", "articulation = ?", *where]
        args = [embedder, embedder_version, bucket, *fargs]
        # rank on (uid, similarity) only, then fetch the k winners' rows: carrying all columns
        # through the top-k made the query 2-3x slower (bench/memory_retrieval.py)
        sql = (f"WITH top AS (SELECT uid, list_cosine_similarity(embedding, ?::FLOAT[]) AS similarity "
               f"FROM affordance_memory WHERE {' AND '.join(where)} ORDER BY similarity DESC, uid LIMIT ?) "
               f"SELECT {', '.join('m.' + c for c in COLUMNS)}, top.similarity FROM top "
               f"JOIN affordance_memory m USING (uid) ORDER BY top.similarity DESC, m.uid")
        rows = self.con.execute(sql, [query, *args, int(k)]).fetchall()
        return [Hit(float(r[-1]), _entry(r[:-1])) for r in rows]

    def reembed(self, root: DataRoot, embedder: Embedder) -> int:
        """Replace every row's embedding with ``embedder``'s, in one transaction. Returns the row count."""
        rows = self.con.execute("SELECT uid, crop_ref FROM affordance_memory ORDER BY uid").fetchall()
        updates = []
        for uid, crop_ref in rows:
            crop, cloud, _ = load_part_view(root, crop_ref.split("#", 1)[0])
            updates.append([embedder.embed(crop, cloud).tolist(), embedder.dim, embedder.name, embedder.version, uid])
        self.con.execute("BEGIN TRANSACTION")
        try:
            self.con.executemany("UPDATE affordance_memory SET embedding = ?, embedding_dim = ?, embedder = ?, "
                                 "embedder_version = ? WHERE uid = ?", updates)
            revision.touch(self.catalog)
            self.con.execute("COMMIT")
        except BaseException:
            self.con.execute("ROLLBACK")
            raise
        return len(updates)


def _entry(row) -> MemoryEntry:
    d = dict(zip(COLUMNS, row, strict=True))
    d.pop("embedding_dim")
    for key in ("contact_point_world", "contact_point_part", "embedding"):
        d[key] = list(d[key])
    d["trajectory"] = [list(p) for p in d["trajectory"]]
    return MemoryEntry(**d)


def ingest(catalog: Catalog, root: DataRoot, records: list[EpisodeRecord], embedder: Embedder) -> list[str]:
    """Append every successful articulated episode of ``records`` that is not yet in memory.

    Idempotent (a uid already present is skipped), so it heals a run killed between committing a
    dataset and filling the memory. Returns the uids inserted.
    """
    bank, added = MemoryBank(catalog), []
    for r in records:
        if r.success and r.articulation in BUCKETS and r.episode_index is not None and r.uid not in bank:
            bank.insert(entry_from_episode(root, r, embedder))
            added.append(r.uid)
    return added

