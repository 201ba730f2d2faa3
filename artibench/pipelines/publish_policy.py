"""`artibench publish --checkpoint <train run>`: a trained policy as a Hub model repo.

The repo holds what loading needs and what a reader asks first::

    model.safetensors     the weights (the checkpoint's, normaliser buffers included)
    config.json           the checkpoint's config: format, policy, model, normalization, step, meta
    train_config.json     the training run's config (the dataset, the steps, the optimiser, the seed)
    README.md             the model card: the training dataset (its repo if published), the steps and
                          final loss, the code version and requirements.lock's hash, the evaluation
                          results given with --results, and how to evaluate it

Machine paths (the data root, the dataset's folder) are left out of both configs. Optimiser state
is not published: a published policy is for evaluating and rolling out, and ``--checkpoint
hf:<org>/<name>`` loads it there (``models.checkpoint.resolve_checkpoint``).
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

from huggingface_hub import ModelCard, ModelCardData

from artibench.datasets.provenance import code_version, lock_sha256
from artibench.datasets.root import DataRoot
from artibench.models.checkpoint import CONFIG, WEIGHTS, read_checkpoint_config, resolve_checkpoint

MODEL_CARD = """---
{{ card_data }}
---

# ArtiBench policy `{{ policy }}` ({{ run_id }})

A {{ policy }} policy for articulated-object manipulation (drawers, doors, lids) trained with
[ArtiBench](https://github.com/artibench) on the LeRobot dataset `{{ dataset }}`{{ dataset_link }}:
{{ steps }} optimisation steps{{ loss }}. It acts on the Panda arm's joints from the fused point
cloud, the robot state{{ affordance }}.

- **Training run:** `{{ run_id }}` (checkpoint `{{ checkpoint }}`, step {{ step }})
- **Code version:** `{{ code_version }}` (dependencies: `requirements.lock` sha256 `{{ lock }}`)

### How to use it

```bash
artibench eval policy --checkpoint hf:{{ repo_id }} --levels L0 L1 --seeds 3 --episodes 2
artibench rollout --checkpoint hf:{{ repo_id }} --task open_drawer --episodes 5
```

```python
from artibench.models.checkpoint import load_policy, resolve_checkpoint
policy = load_policy(resolve_checkpoint("hf:{{ repo_id }}"))  # downloaded once into the Hugging Face cache
```

### Training configuration

```json
{{ train_config }}
```

### Evaluation results

{{ results }}
"""


def _train_run(root: DataRoot, checkpoint: str) -> tuple[Path, str, dict, dict]:
    """(checkpoint dir, train run id, its stored config, its metrics) of ``checkpoint``: a train run id
    of the root, or a run or checkpoint directory."""
    run_dir = root.runs_dir / checkpoint
    path = run_dir if run_dir.is_dir() else Path(checkpoint)
    ckpt = resolve_checkpoint(path)
    doc = read_checkpoint_config(ckpt)
    run_id = doc.get("meta", {}).get("run_id") or path.name
    with root.catalog(read_only=True) as c:
        record = c.run_record(run_id, "train")
    config, _, metrics = record if record is not None else ({}, "", {})
    return ckpt, run_id, config, metrics


def _portable_train_config(run_dir: Path, stored: dict) -> dict:
    """The run's training config without machine paths."""
    path = run_dir / "train_config.json"
    doc = json.loads(path.read_text()) if path.is_file() else dict(stored)
    doc.pop("dataset_dir", None)
    doc.pop("environment", None)
    if isinstance(doc.get("train"), dict):
        doc["train"] = {k: v for k, v in doc["train"].items() if k != "home"}
    return doc


def stage_checkpoint(root: DataRoot, checkpoint: str, repo_id: str, license: str, tmp: Path,
                     results: tuple[tuple[str, str], ...] = (), dataset_repo: str | None = None) -> str:
    """Write the model repo of ``checkpoint`` into ``tmp`` (see the module docstring); returns the
    source version (the checkpoint's name). ``results``: (run id, results.md text) to put on the card;
    ``dataset_repo``: the training dataset's Hub repo, where it was published."""
    ckpt, run_id, stored, metrics = _train_run(root, checkpoint)
    doc = read_checkpoint_config(ckpt)
    meta = {k: v for k, v in doc.get("meta", {}).items() if k != "dataset_dir"}
    if dataset_repo:
        meta["dataset_repo_id"] = dataset_repo
    tmp.mkdir(parents=True)
    shutil.copy2(ckpt / WEIGHTS, tmp / WEIGHTS)
    (tmp / CONFIG).write_text(json.dumps({**doc, "meta": meta}, indent=2, sort_keys=True))
    train_config = _portable_train_config(root.runs_dir / run_id, stored)
    (tmp / "train_config.json").write_text(json.dumps(train_config, indent=2, default=str))
    dataset = meta.get("dataset") or (train_config.get("train") or {}).get("dataset", "?")
    data = ModelCardData(license=license, library_name="artibench", pipeline_tag="robotics",
                         tags=["robotics", "artibench", "LeRobot", "diffusion-policy", "articulated-objects"],
                         datasets=[dataset_repo] if dataset_repo else None,
                         artibench={"run_id": run_id, "policy": doc.get("policy"), "step": doc.get("step"),
                                    "dataset": dataset, "code_version": code_version(),
                                    "lock_sha256": lock_sha256()})
    loss = metrics.get("final_loss")
    use_affordance = (doc.get("model") or {}).get("use_affordance", True)
    body = "\n\n".join(f"#### Run `{rid}`\n\n{md.strip()}" for rid, md in results) or \
        "No evaluation results were attached to this card (`artibench publish --checkpoint ... --results <eval run>`)."
    card = ModelCard.from_template(
        data, template_str=MODEL_CARD, policy=doc.get("policy", "?"), run_id=run_id, dataset=dataset,
        dataset_link=f" ([{dataset_repo}](https://huggingface.co/datasets/{dataset_repo}))" if dataset_repo else "",
        steps=doc.get("step", "?"), loss=f", final loss {loss:.4f}" if isinstance(loss, int | float) else "",
        affordance=" and the affordance transferred from memory (contact point and trajectory)" if use_affordance
        else " (the baseline without affordance conditioning)",
        checkpoint=ckpt.name, step=doc.get("step", "?"), code_version=code_version(),
        lock=(lock_sha256() or "none")[:16], repo_id=repo_id,
        train_config=json.dumps(train_config.get("train", train_config), indent=2, default=str), results=body)
    (tmp / "README.md").write_text(str(card))
    return ckpt.name


def check_model_card(text: str) -> list[str]:
    """Problems of a model card as the Hub's client reads it: YAML that parses, the metadata it needs."""
    try:
        meta = ModelCard(text).data.to_dict()
    except Exception as exc:  # huggingface_hub raises ValueError/YAMLError for malformed metadata
        return [f"README.md: the YAML metadata does not parse: {exc}"]
    out = [f"README.md: metadata field {k!r} is missing" for k in ("license", "library_name", "tags")
           if not meta.get(k)]
    if "robotics" not in (meta.get("tags") or []):
        out.append("README.md: tags must include 'robotics'")
    return out
