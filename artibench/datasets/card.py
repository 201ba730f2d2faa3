"""Dataset cards (the Hub's ``README.md``) for published datasets and evaluation results.

A dataset card is LeRobot's own card (``create_lerobot_dataset_card``: the ``LeRobot`` tag, task
category robotics, the ``data/*/*.parquet`` config, ``meta/info.json`` shown) with ArtiBench's
description filled in and its facts added to the YAML metadata under ``artibench:`` — suite name
and version, split manifest hash, levels and counts, predicate versions, code version — so that a
program reads them without parsing prose. ``check_card`` re-reads a card the way
``huggingface_hub.DatasetCard`` does and names what is missing.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import yaml
from huggingface_hub import DatasetCard, DatasetCardData

#: metadata every ArtiBench card carries (checked before upload)
REQUIRED_METADATA = ("license", "task_categories", "tags", "artibench")
PAPER = "ArtiBench / ArtiBrain: generalizable articulated-object manipulation (benchmark L0–L4)"


@dataclass(frozen=True)
class CountRow:
    level: str
    task: str
    variation: str
    attempts: int
    stored: int  # successful episodes kept in the LeRobot data
    frames: int


@dataclass(frozen=True)
class CardInfo:
    """Everything a dataset card states. ``results`` are Markdown sections (evaluation tables)."""

    repo_id: str
    dataset: str
    role: str
    license: str
    suite: str | None
    suite_version: int | None
    suite_sha256: str | None
    split_seed: int | None
    manifest_sha256: str | None
    counts: tuple[CountRow, ...]
    predicates: tuple[str, ...]
    commands: tuple[str, ...]  # how the data was generated, one shell line per run
    lerobot_info: dict
    code_version: str
    sidecars_per_chunk: int
    results: tuple[str, ...] = ()
    links: dict[str, str] = field(default_factory=dict)  # label → URL (results datasets, source datasets)
    lineage: tuple[str, ...] = ()  # "what: hash" lines of the pipeline stage that produced it (artibench run)
    lock_sha256: str | None = None  # requirements.lock's hash: the dependency versions the code ran with
    local_path: str = ""  # not published yet (no repo id): where the dataset's folder is


def _counts_table(rows: tuple[CountRow, ...]) -> str:
    lines = ["| level | task | variation | attempts | stored episodes | frames |", "|---|---|---|---|---|---|"]
    lines += [f"| {r.level} | {r.task} | `{r.variation}` | {r.attempts} | {r.stored} | {r.frames} |" for r in rows]
    return "\n".join(lines)


def _levels(rows: tuple[CountRow, ...]) -> dict[str, dict[str, int]]:
    out: dict[str, dict[str, int]] = {}
    for r in rows:
        d = out.setdefault(r.level, {"variations": 0, "episodes": 0, "frames": 0})
        d["variations"] += 1
        d["episodes"] += r.stored
        d["frames"] += r.frames
    return dict(sorted(out.items()))


def _description(info: CardInfo) -> str:
    suite = (f"**{info.suite}** version {info.suite_version} (suite file sha256 `{info.suite_sha256}`)"
             if info.suite else "none (a single task's scripted demonstrations, not a suite split)")
    manifest = (f"`{info.manifest_sha256}` (seed {info.split_seed}; `artibench/splits/manifest.csv`)"
                if info.manifest_sha256 else "none")
    commands = "\n".join(info.commands) or "(not recorded)"
    links = "".join(f"- {label}: {url}\n" for label, url in info.links.items())
    results = "\n\n".join(info.results) or "No evaluation results were attached to this card."
    lineage = "".join(f"- {line}\n" for line in info.lineage) or "- not produced by `artibench run`\n"
    lock = f" (dependencies: `requirements.lock` sha256 `{info.lock_sha256[:16]}`)" if info.lock_sha256 else ""
    # a card in the dataset's own folder (not published yet: no repo id) describes that folder's layout
    sidecars = "`sidecars/chunk-XXX/<uid>.mcap`" if info.sidecars_per_chunk else "`sidecars/<uid>.mcap`"
    per_folder = f" ({info.sidecars_per_chunk} per\n  folder)" if info.sidecars_per_chunk else ""
    published_files = ("- `artibench/splits/`: the split manifest the episodes were drawn from (when from a suite "
                       "split).\n- `artibench/provenance.json`: the dataset version, the runs that generated it and "
                       "their configs.\n") if info.repo_id else ""  # what publish adds to the folder
    load = (f'ds = LeRobotDataset("{info.repo_id}")        # downloads the v3.0 tag; ds.root holds the sidecars too'
            if info.repo_id else f'ds = LeRobotDataset("{info.dataset}", root="{info.local_path}")\n'
            f'# not published yet: `artibench publish {info.dataset} --repo-id <org>/<name>` uploads it with this card')
    return f"""ArtiBench dataset `{info.dataset}` ({info.role} data): manipulation of articulated objects
(drawers, doors, lids, ovens, laptops, toilets and bins) simulated in ManiSkill3/SAPIEN with
procedural assets and a scripted expert, stored as a LeRobot {info.lerobot_info.get("codebase_version", "v3.0")}
dataset with one MCAP sidecar per episode.

- **Suite:** {suite}
- **Split manifest sha256:** {manifest}
- **Success predicates:** {', '.join(f'`{p}`' for p in info.predicates) or 'none'}
- **Code version:** `{info.code_version}`{lock}
{links}
### Levels, tasks and variations

{_counts_table(info.counts)}

### Files

- `data/`, `videos/`, `meta/`: the LeRobot dataset (camera RGB as video, robot state, fused point
  cloud stored flat, action, instruction as `task`, `variation`, `level`, `next.success`).
- {sidecars}: one MCAP sidecar per episode attempt{per_folder}: depth, segmentation, camera
  calibration, simulator state, joint states, events, plan and
  affordance (Foxglove schemas; `/sim/state`, `/plan` and `/affordance` are JSON with their JSON
  Schemas). `artibench/episodes.jsonl` maps each episode to its sidecar
  (`sidecar_path`, `sidecar_sha256`) and holds its seed, level, task and success.
{published_files}
### Lineage

{lineage}
### How it was generated

```bash
{commands}
```

### How to load it

```python
from lerobot.datasets.lerobot_dataset import LeRobotDataset
{load}
frame = ds[0]
# a sidecar, with the mcap reader (pip install mcap)
import json; rec = json.loads(open(ds.root / "artibench/episodes.jsonl").readline())
sidecar = ds.root / rec["sidecar_path"]
```

### Evaluation results

{results}"""


def dataset_card(info: CardInfo) -> DatasetCard:
    """The card of a published dataset (LeRobot's template and metadata plus ArtiBench's)."""
    from lerobot.datasets.utils import create_lerobot_dataset_card

    tags = ["artibench", "articulated-objects", "maniskill", "mcap"] + ([info.suite] if info.suite else [])
    card = create_lerobot_dataset_card(tags=tags, dataset_info=info.lerobot_info, license=info.license,
                                       repo_id=info.repo_id, dataset_description=_description(info),
                                       paper=PAPER)
    card.data.pretty_name = f"ArtiBench {info.dataset}"
    card.data.artibench = {
        "dataset": info.dataset, "role": info.role, "suite": info.suite, "suite_version": info.suite_version,
        "suite_sha256": info.suite_sha256, "split_seed": info.split_seed, "manifest_sha256": info.manifest_sha256,
        "levels": _levels(info.counts), "predicates": list(info.predicates), "code_version": info.code_version,
        "lock_sha256": info.lock_sha256,
    }
    return _stable(card)


RESULTS_TEMPLATE = """---
{{ card_data }}
---

# ArtiBench evaluation results: run `{{ run_id }}`

Per-episode results of evaluating **{{ agent }}** on suite **{{ suite }}** (levels {{ levels }}, {{ seeds }}
seed(s)); success rates are mean ± Student-t 95 % interval over seeds.

{{ links }}

{{ table }}

## Files

- `results/episodes.parquet`: one row per episode (uid, level, task, variation, seed, success,
  failure reason, failing frame, frames, sidecar sha256); the rollouts dataset's
  `artibench/episodes.jsonl` maps each uid to its recording data and sidecar.
- `results/results.md`, `results/results.csv`, `results/results.png`: the per-level table and plot.
- `results/eval_config.json`: the evaluation's configuration (agent, checkpoint, seeds, manifest hash).

```python
from datasets import load_dataset
rows = load_dataset("{{ repo_id }}", split="train")  # the per-episode table
```

- **Code version:** `{{ code_version }}`
"""


def results_card(repo_id: str, run_id: str, config: dict, table_md: str, links: dict[str, str],
                 license: str, code_version: str) -> DatasetCard:
    """The card of a published evaluation run (a small tabular dataset)."""
    data = DatasetCardData(
        license=license, task_categories=["robotics"], tags=["artibench", "evaluation", "LeRobot"],
        pretty_name=f"ArtiBench results {run_id}",
        configs=[{"config_name": "default", "data_files": "results/episodes.parquet"}],
        artibench={"run_id": run_id, "agent": config.get("agent"), "suite": config.get("suite"),
                   "manifest_sha256": config.get("manifest_sha256"), "levels": list(config.get("levels", [])),
                   "code_version": code_version},
    )
    link_md = "\n".join(f"- {label}: {url}" for label, url in links.items())
    card = DatasetCard.from_template(data, template_str=RESULTS_TEMPLATE, repo_id=repo_id, run_id=run_id,
                                     agent=config.get("agent", "?"), suite=config.get("suite", "?"),
                                     levels=", ".join(config.get("levels", [])), seeds=config.get("seeds", "?"),
                                     links=link_md, table=table_md, code_version=code_version)
    return _stable(card)


def _stable(card: DatasetCard) -> DatasetCard:
    """The card with its YAML metadata in sorted key order: huggingface_hub's ordering of the metadata
    keys varies between processes (hash-seeded), and a card must be byte-identical for identical
    data, or re-publishing an unchanged dataset would make a commit. Re-parsed: what the Hub reads."""
    meta = yaml.safe_dump(card.data.to_dict(), sort_keys=True, allow_unicode=True)
    return DatasetCard(f"---\n{meta}---\n{card.text}")


def check_card(text: str) -> list[str]:
    """Problems of a card as the Hub's client reads it: YAML that parses, the required metadata."""
    try:
        card = DatasetCard(text)
    except Exception as exc:  # huggingface_hub raises ValueError/YAMLError for malformed metadata
        return [f"README.md: the YAML metadata does not parse: {exc}"]
    meta = card.data.to_dict()
    out = [f"README.md: metadata field {k!r} is missing" for k in REQUIRED_METADATA if not meta.get(k)]
    if "robotics" not in (meta.get("task_categories") or []):
        out.append("README.md: task_categories must include 'robotics'")
    return out
