"""``train``'s settings: the policy as a typed subcommand whose flags are its model's, and the training's own.

``artibench train dp-tiny --horizon 16 --steps 200``: the subcommand picks a policy at a preset size
(``configuration.CHOICES``), every model setting is a field of ``ArtiDiffusionConfig`` (defined,
defaulted and validated there once), and the rest are ``TrainConfig``'s. An experiment file's
``[train]`` table is the same settings, flat: ``policy`` and ``preset`` pick the model and its fields
override it (``train_config_of``).
"""

from __future__ import annotations

import typing
from dataclasses import dataclass, fields, replace
from pathlib import Path
from typing import Annotated, Literal

import tyro

from artibench.datasets.root import validate_name
from artibench.datasets.schema import check_fields, cli_fields
from artibench.models.artidiffusion.configuration import (
    CHOICE_DESCRIPTIONS,
    CHOICES,
    POLICIES,
    PRESETS,
    ArtiDiffusionConfig,
    make_config,
)
from artibench.pipelines.sampling import parse_oversample
from artibench.pipelines.tracked_run import check_wandb_mode

#: the policy of a new run when none is named
DEFAULT_CHOICE = "artidiffusion"
#: one subcommand per policy and preset size (``configuration.CHOICES``): ``artidiffusion``, ``dp``,
#: ``artidiffusion-tiny``, ``dp-tiny``, the model's flags after it; or none (``auto``, None): the
#: default policy for a new run, the run's own model on resume
PolicyChoice = typing.Union[tuple(  # noqa: UP007 -- built at run time
    Annotated[ArtiDiffusionConfig, tyro.conf.subcommand(name, default=cfg, description=CHOICE_DESCRIPTIONS[name])]
    for name, cfg in CHOICES.items()) + (Annotated[None, tyro.conf.subcommand(
        "auto", description=f"{DEFAULT_CHOICE} for a new run; the run's own model with --resume")],)]


@dataclass
class TrainConfig:
    """Train a policy on a stored ArtiBench dataset. The policy is the subcommand (artidiffusion; dp,
    the baseline without affordance conditioning; -tiny for the test-sized model), and its model
    settings are its flags. Without one: artidiffusion, or with --resume the run's own model."""

    policy: Annotated[PolicyChoice, tyro.conf.arg(name="")] = None
    dataset: str = "quickstart/open_drawer"  # dataset name in the data root (<suite>/<split>)
    # optimisation steps in all (a resumed run continues to this number); the default trains ArtiBench-S's
    # training split in well under an hour here from the sample cache (docs/BENCHMARKS.md, "The policy")
    steps: int = 22000
    batch_size: int = 48  # samples per optimisation step
    lr: float = 3e-4  # AdamW peak learning rate (cosine schedule after a linear warm-up)
    weight_decay: float = 1e-6
    warmup_steps: int = 100
    # PATTERN=K: each sample of a variation matching PATTERN (fnmatch over variation ids, e.g. 'open_*')
    # appears K times per epoch; the first matching rule wins (pipelines/sampling.py)
    oversample: tuple[str, ...] = ()
    ema: bool | None = None  # average the weights (EMA, as Diffusion Policy); None: on, or the stored run's on resume
    seed: int = 0  # seeds the weights, the sample order and the diffusion noise
    save_every: int = 500  # steps between checkpoints (a kill loses at most this many)
    log_every: int = 25
    # read every sample once into memory (about 7 kB each at the default model) and draw the batches
    # in-process: the same batches in the same order as the streamed loader, without a worker
    # reading beside the model step on the same cores (docs/BENCHMARKS.md, "Samples cached in memory")
    cache_samples: bool = True
    num_workers: int = 1  # DataLoader worker processes when cache_samples is False (0: in-process)
    run_id: str | None = None  # default: train-<policy>-<UTC time>
    resume: bool = False  # continue run_id from its last checkpoint
    # start a new run from these weights: a run or checkpoint directory, or hf:<org>/<name>[@revision]; its
    # model config and normalisation are taken (a policy subcommand must equal them), the optimiser starts anew
    init_from: str | None = None
    wandb_mode: Literal["offline", "online", "disabled"] | None = None  # default: $WANDB_MODE, else offline
    wandb_project: str = "artibench"
    home: Path | None = None  # data root (default $ARTIBENCH_HOME or ~/.artibench)
    device: str = "cpu"
    progress: bool = True

    def __post_init__(self) -> None:
        validate_name(self.dataset)
        if self.policy is not None and not isinstance(self.policy, ArtiDiffusionConfig):
            raise ValueError(f"TrainConfig.policy must be a model config (configuration.CHOICES) or None, got "
                             f"{self.policy!r}")
        for name in ("steps", "batch_size", "save_every", "log_every"):
            if getattr(self, name) < 1:
                raise ValueError(f"TrainConfig.{name} must be >= 1, got {getattr(self, name)!r}")
        if self.warmup_steps < 0 or self.num_workers < 0:
            raise ValueError("TrainConfig.warmup_steps and num_workers must be >= 0")
        if not self.lr > 0:
            raise ValueError(f"TrainConfig.lr must be > 0, got {self.lr!r}")
        if self.weight_decay < 0:
            raise ValueError(f"TrainConfig.weight_decay must be >= 0, got {self.weight_decay!r}")
        check_wandb_mode("TrainConfig", self.wandb_mode)
        if self.resume and self.init_from:
            raise ValueError("--init-from starts a new run from a checkpoint's weights; --resume continues a run "
                             "from its own: give one of them")
        if self.resume and not self.run_id:
            raise ValueError("--resume needs --run-id (the run to continue)")
        if self.run_id is not None:
            validate_name(self.run_id.lower())
        parse_oversample(self.oversample)

    def resumed_oversample(self, stored: dict, path: Path) -> tuple[str, ...]:
        """The stored run's oversampling (the sample order depends on it); a different explicit one
        is refused."""
        was = tuple(stored["train"].get("oversample", ()))
        if self.oversample and tuple(self.oversample) != was:
            raise ValueError(f"run {self.run_id!r} was trained with oversample={list(was)}, not "
                             f"{list(self.oversample)}; resume it without --oversample (stored in {path})")
        return was

    def resumed_ema(self, stored: dict, path: Path) -> bool:
        """Whether a resumed run averages its weights: as it was trained (runs stored before the
        option existed did not); an explicit ``ema`` that disagrees is refused."""
        was = bool(stored["train"].get("ema", False))
        if self.ema is not None and self.ema != was:
            raise ValueError(f"run {self.run_id!r} was trained with ema={was}, not {self.ema}; resume it without "
                             f"--ema (stored in {path})")
        return was

    def new_model_config(self) -> ArtiDiffusionConfig:
        """The model a new run trains: the policy given, else the default one."""
        return self.policy if self.policy is not None else CHOICES[DEFAULT_CHOICE]

    def resumed_model_config(self, stored: dict, path: Path) -> ArtiDiffusionConfig:
        """The model config a resume continues with: the stored run's, read from ``path``.

        Without a policy (None) the stored config is taken whole, so a run resumes after a preset's
        defaults change; a policy given must be the stored config exactly, and any difference is refused,
        naming each field. Fields missing from the stored config (runs stored before they existed) take
        their defaults.
        """
        model = ArtiDiffusionConfig.from_dict(stored["model"])
        if self.policy is None or self.policy == model:
            return model
        raise ValueError(f"run {self.run_id!r} was trained with another model config: {self._differences(model)}; "
                         f"resume it without a policy subcommand to continue with the stored one (stored in {path})")

    def initial_model_config(self, model: ArtiDiffusionConfig, where: str) -> ArtiDiffusionConfig:
        """The model an ``init_from`` run trains: the checkpoint's (``where``), which a policy given must equal."""
        if self.policy is None or self.policy == model:
            return model
        raise ValueError(f"--init-from {where} holds another model config: {self._differences(model)}; give no "
                         f"policy subcommand to train the checkpoint's")

    def _differences(self, model: ArtiDiffusionConfig) -> str:
        return ", ".join(f"{f.name}={getattr(self.policy, f.name)!r} (stored {getattr(model, f.name)!r})"
                         for f in fields(model) if getattr(self.policy, f.name) != getattr(model, f.name))


@dataclass(frozen=True)
class PolicyPick:
    """How a flat table of settings (an experiment's ``[train]``) names its model: a policy at a preset
    size, which the table's model fields (``ArtiDiffusionConfig``'s) then override."""

    policy: Literal[tuple(POLICIES)] = "artidiffusion"  # type: ignore[valid-type]
    preset: Literal[tuple(PRESETS)] = "default"  # type: ignore[valid-type]


def model_fields() -> set[str]:
    """The model settings a flat table may set: ``ArtiDiffusionConfig``'s command-line fields."""
    return set(cli_fields(ArtiDiffusionConfig))


def flat_fields() -> set[str]:
    """Every setting of a flat ``train`` table: the pick, the model's and ``TrainConfig``'s own."""
    return {f.name for f in fields(PolicyPick)} | model_fields() | {f.name for f in fields(TrainConfig)}


def train_config_of(values: dict) -> TrainConfig:
    """A ``TrainConfig`` from a flat table: ``policy`` and ``preset`` pick the model, its fields override
    it, and the rest are ``TrainConfig``'s; an unknown key is an error naming it."""
    unknown = sorted(set(values) - flat_fields())
    if unknown:
        raise ValueError(f"unknown train setting(s) {unknown}")
    pick = PolicyPick(**{k: values[k] for k in ("policy", "preset") if k in values})
    model = {k: v for k, v in values.items() if k in model_fields()}
    rest = {k: v for k, v in values.items() if k not in model and k not in ("policy", "preset")}
    return TrainConfig(policy=replace(make_config(pick.policy, pick.preset), **model), **rest)


def check_flat(values: dict, label: str, fail) -> None:
    """Each value of a flat table strictly of its field's type (``datasets.schema.check_fields``)."""
    check_fields(PolicyPick, values, label, fail)
    check_fields(ArtiDiffusionConfig, {k: v for k, v in values.items() if k in model_fields()}, label, fail)
    check_fields(TrainConfig, {k: v for k, v in values.items() if k != "policy"}, label, fail)
