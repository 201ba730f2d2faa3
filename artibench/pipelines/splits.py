"""`artibench splits` and `artibench suite show`: the suite and its split manifests."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from artibench.datasets.root import default_home
from artibench.datasets.splits import build_manifest, write_manifest
from artibench.datasets.suite import load_suite, render_suite
from artibench.envs.suite_envs import UnsupportedVariation, task_spec_for


@dataclass
class SplitsConfig:
    """Which suite, which seed, how many episodes per variation, where to write."""

    suite: str = "artibench-s"  # suite name or YAML path
    seed: int = 0  # split seed
    train_episodes: int = 50  # episodes per training variation
    test_episodes: int = 25  # episodes per test variation
    home: Path | None = None  # data root; default $ARTIBENCH_HOME or ~/.artibench
    out: Path | None = None  # default <home>/splits/<suite>/seed-<seed>
    overwrite: bool = False  # replace a manifest that differs (the suite file changed)


def show_suite(name: str) -> str:
    """The suite's listing (counts, then every variation by split and level), and which variations
    this version can simulate: the others are named with the reason (as ``generate`` names them)."""
    suite = load_suite(name)
    missing = []
    for v in suite.variations.values():
        try:
            task_spec_for(suite, v)
        except UnsupportedVariation as exc:
            missing.append(f"  {exc}")
    n = len(suite.variations)
    lines = [render_suite(suite), "", f"simulated: {n - len(missing)} of {n} variations"]
    if missing:
        lines += [f"not simulated yet ({len(missing)}):", *missing]
    return "\n".join(lines)


def make_splits(cfg: SplitsConfig) -> str:
    """Write the manifest and return a short summary of what was written where."""
    suite = load_suite(cfg.suite)
    manifest = build_manifest(suite, cfg.seed, cfg.train_episodes, cfg.test_episodes)
    home = Path(cfg.home) if cfg.home is not None else default_home()
    out = Path(cfg.out) if cfg.out is not None else home / "splits" / suite.name / f"seed-{cfg.seed}"
    path = write_manifest(manifest, out, overwrite=cfg.overwrite)
    by = {}
    for r in manifest.rows:
        by[(r.split, r.level)] = by.get((r.split, r.level), 0) + 1
    parts = ", ".join(f"{s} {lv}: {n}" for (s, lv), n in sorted(by.items()))
    return (f"manifest  {path}\nsha256    {manifest.sha256}\nsuite     {suite.name} (sha256 {suite.sha256[:12]}), "
            f"seed {cfg.seed}\nrows      {len(manifest.rows)} ({parts})\nleakage   none (checked)")
