"""The registries of envs and experts: every stored expert id resolves, an id is registered once."""

import pytest

from artibench.datasets.suite import load_suite
from artibench.envs.experts.base import EXPERTS, IKExpert, register_expert
from artibench.envs.experts.drawer_expert import DrawerExpert, DrawerExpertConfig
from artibench.envs.registry import ENVS
from artibench.envs.suite_envs import UnsupportedVariation, task_spec_for
from artibench.envs.tasks.articulated import ArticulatedTaskEnv


def test_every_suite_variations_expert_and_env_is_registered():
    suite = load_suite("artibench-s")
    seen = set()
    for v in suite.variations.values():
        try:
            spec = task_spec_for(suite, v)
        except UnsupportedVariation:
            continue
        assert spec.expert in EXPERTS and spec.env_id in ENVS
        seen.add(spec.expert)
    assert len(seen) >= 5


def test_a_tuned_version_is_its_class_with_its_config():
    expert = EXPERTS["drawer_ik@2"]()
    assert type(expert) is DrawerExpert and expert.config == DrawerExpertConfig(finger_axis=-1.0)
    assert isinstance(EXPERTS["hinge_push@1"](), IKExpert)
    assert all(issubclass(cls, ArticulatedTaskEnv) for cls in ENVS.values())


def test_an_expert_id_is_registered_once():
    with pytest.raises(ValueError, match="expert 'drawer_ik@1' is registered twice"):
        register_expert("drawer_ik@1")(DrawerExpert)
    with pytest.raises(ValueError, match="DrawerExpertConfig.posture_restarts must be >= 0"):
        DrawerExpertConfig(posture_restarts=-1)
