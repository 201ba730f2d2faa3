"""``train``'s settings: the policy subcommand and its model flags, and the same settings flat."""

from dataclasses import replace

import pytest
import tyro

from artibench.models.artidiffusion.configuration import CHOICES, make_config
from artibench.pipelines.train_config import TrainConfig, check_flat, model_fields, train_config_of


def parse(*args: str) -> TrainConfig:
    return tyro.cli(TrainConfig, args=list(args), config=(tyro.conf.CascadeSubcommandArgs,))


def test_the_subcommand_picks_the_policy_and_its_flags_set_the_model():
    cfg = parse("--steps", "7", "dp-tiny", "--horizon", "16", "--down-dims", "16", "32")
    assert cfg.steps == 7 and cfg.policy == make_config("dp", "tiny", horizon=16, down_dims=(16, 32))
    assert parse("artidiffusion", "--contact-frame").policy.contact_frame is True
    assert parse("dp").policy == CHOICES["dp"] and CHOICES["dp"].use_affordance is False


def test_without_a_subcommand_a_new_run_trains_the_default_policy():
    cfg = parse("--steps", "3")
    assert cfg.policy is None and cfg.new_model_config() == CHOICES["artidiffusion"]


def test_the_flat_form_is_the_same_config_as_the_command_line():
    flat = train_config_of({"policy": "dp", "preset": "tiny", "horizon": 16, "steps": 7})
    assert flat == parse("--steps", "7", "dp-tiny", "--horizon", "16")
    assert train_config_of({}).policy == CHOICES["artidiffusion"]


def test_what_the_policy_name_fixes_is_no_flag():
    assert {"use_affordance", "state_dim", "action_dim"}.isdisjoint(model_fields())
    assert {"horizon", "crop_radius", "action_space"} <= model_fields()
    with pytest.raises(SystemExit):
        parse("dp", "--use-affordance")


def test_bad_settings_are_named():
    with pytest.raises(ValueError, match=r"\[train\]\.horizon: input should be a valid integer"):
        check_flat({"horizon": "16"}, "[train]", ValueError)
    with pytest.raises(ValueError, match=r"\[train\]\.policy: input should be"):
        check_flat({"policy": "dpp"}, "[train]", ValueError)
    with pytest.raises(ValueError, match="ArtiDiffusionConfig.horizon=7"):
        train_config_of({"preset": "tiny", "horizon": 7})
    with pytest.raises(ValueError, match="ArtiDiffusionConfig.action_space='hand'"):
        replace(CHOICES["dp"], action_space="hand")
