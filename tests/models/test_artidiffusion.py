"""ArtiDiffusion's contracts: config validation, shapes, deterministic DDIM, the dp baseline."""

import json

import numpy as np
import pytest
import torch

from artibench.datasets import features as F
from artibench.models.artidiffusion import ArtiDiffusionConfig, Normalization, make_config
from artibench.models.artidiffusion.modeling import ArtiDiffusionPolicy
from artibench.models.artidiffusion.processor import crop_centers, crop_points, first_points, resample_trajectory

NORM = Normalization([-1.0] * 16, [1.0] * 16, [-2.0] * 8, [2.0] * 8)


def _batch(cfg: ArtiDiffusionConfig, B: int = 3, points: int = 200, seed: int = 0) -> dict:
    g = torch.Generator().manual_seed(seed)
    return {F.OBS_STATE: torch.rand(B, cfg.n_obs_steps, 16, generator=g) * 2 - 1,
            F.OBS_POINTCLOUD: torch.rand(B, cfg.n_obs_steps, points * 6, generator=g),
            F.ACTION: torch.rand(B, cfg.horizon, 8, generator=g) * 4 - 2,
            F.AFFORDANCE_CONTACT: torch.rand(B, 3, generator=g),
            F.AFFORDANCE_TRAJECTORY: torch.rand(B, cfg.traj_len, 3, generator=g)}


@pytest.mark.parametrize("field, value, needle", [
    ("horizon", 7, "horizon=7 must be a multiple of 2"),
    ("n_action_steps", 20, "n_action_steps=20 must be <= horizon"),
    ("n_points", 0, "n_points must be >= 1"),
    ("down_dims", (30, 64), "multiples of n_groups"),
    ("num_inference_steps", 500, "num_inference_steps=500 must be <="),
    ("beta_schedule", "cubic", "beta_schedule='cubic'"),
])
def test_bad_config_value_is_named(field, value, needle):
    with pytest.raises(ValueError, match="ArtiDiffusionConfig") as info:
        make_config("artidiffusion", "tiny", **{field: value})
    assert needle in str(info.value)


def test_unknown_policy_preset_and_field():
    with pytest.raises(ValueError, match="unknown policy 'bc'"):
        make_config("bc")
    with pytest.raises(ValueError, match="unknown model preset 'huge'"):
        make_config("dp", "huge")
    with pytest.raises(ValueError, match=r"unknown field\(s\) \['depth'\]"):
        ArtiDiffusionConfig.from_dict({"depth": 3})


def test_normalization_rejects_inverted_range():
    with pytest.raises(ValueError, match="action_min exceeds action_max"):
        Normalization([0.0], [1.0], [2.0], [1.0])


def test_loss_is_finite_and_trains_every_encoder():
    cfg = make_config("artidiffusion", "tiny")
    policy = ArtiDiffusionPolicy(cfg, NORM)
    loss = policy.compute_loss(_batch(cfg), generator=torch.Generator().manual_seed(0))
    assert torch.isfinite(loss) and loss.item() > 0
    loss.backward()
    for name in ("pointnet", "state_encoder", "contact_encoder", "trajectory_encoder", "unet"):
        grads = [p.grad for p in getattr(policy, name).parameters()]
        assert all(g is not None for g in grads) and any(g.abs().sum() > 0 for g in grads), name


def test_padded_actions_leave_the_loss():
    cfg = make_config("artidiffusion", "tiny")
    policy = ArtiDiffusionPolicy(cfg, NORM)
    batch = _batch(cfg)
    plain = policy.compute_loss(batch, generator=torch.Generator().manual_seed(1))
    batch["action_is_pad"] = torch.zeros(3, cfg.horizon, dtype=torch.bool)
    assert torch.allclose(policy.compute_loss(batch, generator=torch.Generator().manual_seed(1)), plain)
    batch["action_is_pad"][:, 4:] = True  # LeRobot pads past an episode's end: those steps do not count
    masked = policy.compute_loss(batch, generator=torch.Generator().manual_seed(1))
    assert torch.isfinite(masked) and not torch.allclose(masked, plain)


@pytest.mark.parametrize("sampler", ["ddim", "ddpm"])
def test_sampling_with_a_fixed_seed_is_deterministic(sampler):
    cfg = make_config("artidiffusion", "tiny")
    policy = ArtiDiffusionPolicy(cfg, NORM).eval()
    batch = _batch(cfg)
    a = policy.sample_actions(batch, sampler, generator=torch.Generator().manual_seed(7))
    b = policy.sample_actions(batch, sampler, generator=torch.Generator().manual_seed(7))
    c = policy.sample_actions(batch, sampler, generator=torch.Generator().manual_seed(8))
    assert a.shape == (3, cfg.horizon, 8)
    assert torch.equal(a, b)
    assert not torch.equal(a, c)
    # unnormalised into the action range (clip_sample keeps samples in [-1, 1] before that)
    assert a.min() >= -2.0 - 1e-5 and a.max() <= 2.0 + 1e-5


def test_predict_action_contract_and_history():
    cfg = make_config("artidiffusion", "tiny", n_obs_steps=2, horizon=8, n_action_steps=4)
    policy = ArtiDiffusionPolicy(cfg, NORM).eval()
    obs = {F.OBS_STATE: np.zeros(16, np.float32), F.OBS_POINTCLOUD: np.random.rand(200, 6).astype(np.float32),
           "affordance": {"contact_point": [0.1, 0.2, 0.3], "trajectory": [[0.1, 0.2, 0.3], [0.0, 0.2, 0.3]]}}
    chunk = policy.predict_action(obs, seed=3)
    assert chunk.shape == (4, 8) and chunk.dtype == np.float32
    policy.reset()
    assert np.array_equal(policy.predict_action(obs, seed=3), chunk)
    # a frame passed to observe() is in the next condition, as one passed to predict_action is
    earlier = {**obs, F.OBS_STATE: np.full(16, 0.5, np.float32)}
    policy.reset()
    policy.observe(earlier)
    after_observe = policy.predict_action(obs, seed=3)
    policy.reset()
    policy.predict_action(earlier)
    assert np.array_equal(policy.predict_action(obs, seed=3), after_observe)
    assert not np.array_equal(after_observe, chunk)
    with pytest.raises(ValueError, match="needs observation\\['affordance'\\]"):
        policy.predict_action({k: v for k, v in obs.items() if k != "affordance"})


def test_dp_baseline_has_no_affordance_encoders():
    cfg = make_config("dp", "tiny")
    policy = ArtiDiffusionPolicy(cfg, NORM).eval()
    assert not hasattr(policy, "contact_encoder") and not hasattr(policy, "trajectory_encoder")
    assert cfg.global_cond_dim == cfg.pointnet_dims[-1] + cfg.state_dims[-1]
    obs = {F.OBS_STATE: np.zeros(16, np.float32), F.OBS_POINTCLOUD: np.random.rand(200, 6).astype(np.float32)}
    assert policy.predict_action(obs).shape == (cfg.n_action_steps, 8)


def test_the_affordance_changes_the_actions():
    cfg = make_config("artidiffusion", "tiny")
    torch.manual_seed(0)
    policy = ArtiDiffusionPolicy(cfg, NORM).eval()
    batch = _batch(cfg, B=1)
    a = policy.sample_actions(batch, generator=torch.Generator().manual_seed(0))
    batch[F.AFFORDANCE_CONTACT] = batch[F.AFFORDANCE_CONTACT] + 0.5
    b = policy.sample_actions(batch, generator=torch.Generator().manual_seed(0))
    assert not torch.allclose(a, b)


def test_resample_trajectory_by_arc_length():
    traj = np.array([[0, 0, 0], [1, 0, 0], [1, 3, 0]], dtype=np.float32)  # length 4
    out = resample_trajectory(traj, 5)
    assert out.shape == (5, 3)
    np.testing.assert_allclose(out[0], traj[0])
    np.testing.assert_allclose(out[-1], traj[-1])
    np.testing.assert_allclose(np.linalg.norm(np.diff(out, axis=0), axis=1), 1.0, atol=1e-6)
    with pytest.raises(ValueError, match="trajectory is empty"):
        resample_trajectory(np.zeros((0, 3)), 4)


def test_first_points_needs_enough_points():
    cloud = torch.arange(10 * 6, dtype=torch.float32).reshape(1, 60)
    assert torch.equal(first_points(cloud, 4), cloud.reshape(1, 10, 6)[:, :4])
    with pytest.raises(ValueError, match="has 10 points; the model needs 20"):
        first_points(cloud, 20)


def test_crop_points_keeps_the_neighbourhood_in_stored_order():
    # 6 points on the x axis at 0, 1, …, 5 m; rgb holds each point's index
    cloud = torch.zeros(6, 6)
    cloud[:, 0] = torch.tensor([0.0, 5.0, 1.0, 4.0, 2.0, 3.0])
    cloud[:, 3] = torch.arange(6.0)
    at = torch.tensor([[0.0, 0.0, 0.0]])  # (K=1, 3)
    out = crop_points(cloud.flatten(), at, 2.0, 4)  # inside: x = 0, 1, 2 (stored indices 0, 2, 4)
    assert out[:, 3].tolist() == [0.0, 2.0, 4.0, 0.0]  # in stored order, repeated to fill
    assert torch.equal(crop_points(out, at, 2.0, 4), out)  # idempotent: a cropped window crops to itself
    two = torch.tensor([[0.0, 0.0, 0.0], [5.0, 0.0, 0.0]])  # any centre counts
    assert crop_points(cloud, two, 0.5, 2)[:, 3].tolist() == [0.0, 1.0]
    far = torch.tensor([[4.4, 9.0, 0.0]])  # nothing within 1 m: the nearest point (x = 4) alone
    assert crop_points(cloud, far, 1.0, 3)[:, 3].tolist() == [3.0, 3.0, 3.0]
    batched = crop_points(cloud.expand(2, 3, 6, 6), at.expand(2, 3, 1, 3), 2.0, 4)
    assert batched.shape == (2, 3, 4, 6) and torch.equal(batched[1, 2], out)
    assert crop_centers(torch.zeros(2, 3), torch.ones(2, 5, 3)).shape == (2, 6, 3)


def test_crop_radius_hides_points_outside_it():
    """With ``crop_radius`` the condition ignores points far from the contact point and trajectory
    (a distractor beside the object) and still reads those near it."""
    cfg = make_config("artidiffusion", "tiny", crop_radius=0.3)
    torch.manual_seed(0)
    policy = ArtiDiffusionPolicy(cfg, NORM).eval()
    b = _batch(cfg, B=1, points=cfg.n_points * 2)
    b[F.AFFORDANCE_CONTACT] = torch.zeros(1, 3)
    b[F.AFFORDANCE_TRAJECTORY] = torch.zeros(1, cfg.traj_len, 3)
    cloud = b[F.OBS_POINTCLOUD].reshape(1, 1, -1, 6)
    cloud[..., :3] = cloud[..., :3] * 0.3  # every point within 0.3 * sqrt(3) of the origin …
    cloud[..., :cfg.n_points, :3] *= 0.5  # … and the first n_points within 0.26
    base = policy.encode(b)
    moved = {**b, F.OBS_POINTCLOUD: cloud.clone()}
    moved[F.OBS_POINTCLOUD][..., -1, :3] = 2.0  # a far point (outside the crop) elsewhere
    assert torch.allclose(policy.encode(moved), base)
    near = {**b, F.OBS_POINTCLOUD: cloud.clone()}
    near[F.OBS_POINTCLOUD][..., 0, :3] = 0.01  # a point inside the crop moved
    assert not torch.allclose(policy.encode(near), base)
    with pytest.raises(ValueError, match="crop_radius > 0 needs use_affordance=True"):
        make_config("dp", "tiny", crop_radius=0.3)
    with pytest.raises(ValueError, match="crop_radius must be >= 0"):
        make_config("artidiffusion", "tiny", crop_radius=-0.1)


def test_default_preset_crops_and_old_checkpoints_read_the_whole_cloud():
    """The default artidiffusion reads the part's neighbourhood (0.3 m), dp the whole cloud, and a
    config stored before ``crop_radius`` existed loads with the whole cloud it was trained on."""
    assert make_config("artidiffusion").crop_radius == 0.3
    assert make_config("dp").crop_radius == 0.0
    assert make_config("artidiffusion", crop_radius=0.0).crop_radius == 0.0
    stored = json.loads(make_config("artidiffusion").to_json())
    assert ArtiDiffusionConfig.from_dict(stored).crop_radius == 0.3
    del stored["crop_radius"]
    assert ArtiDiffusionConfig.from_dict(stored).crop_radius == 0.0


def test_contact_frame_needs_the_affordance():
    with pytest.raises(ValueError, match="contact_frame=True needs use_affordance=True"):
        make_config("dp", "tiny", contact_frame=True)
    assert not make_config("dp", "tiny").contact_frame


def test_contact_frame_reads_offsets_from_the_contact_point():
    """With the world-frame inputs zeroed, PointNet and the state MLP see only offsets from the contact
    point: moving the cloud, the hand and the contact point together leaves their features unchanged,
    while moving the contact point alone changes them."""
    from artibench.models.artidiffusion.modeling import TCP_XYZ

    cfg = make_config("artidiffusion", "tiny", contact_frame=True)
    torch.manual_seed(0)
    policy = ArtiDiffusionPolicy(cfg, NORM).eval()
    assert policy.pointnet.point_mlp[0].in_features == 9
    assert policy.state_encoder[0].in_features == 16 + 3
    with torch.no_grad():
        policy.pointnet.point_mlp[0].weight[:, :6] = 0.0
        policy.state_encoder[0].weight[:, :16] = 0.0
    batch = _batch(cfg, B=2)

    def features(b):
        n = cfg.pointnet_dims[-1] + cfg.state_dims[-1]
        return policy.encode(b)[:, :n]

    shift = torch.tensor([0.3, -0.2, 0.1])
    moved = dict(batch)
    cloud = batch[F.OBS_POINTCLOUD].reshape(2, 1, -1, 6).clone()
    cloud[..., :3] += shift
    moved[F.OBS_POINTCLOUD] = cloud
    state = batch[F.OBS_STATE].clone()
    state[..., TCP_XYZ] += shift
    moved[F.OBS_STATE] = state
    moved[F.AFFORDANCE_CONTACT] = batch[F.AFFORDANCE_CONTACT] + shift
    assert torch.allclose(features(batch), features(moved), atol=1e-5)
    contact_only = dict(batch, **{F.AFFORDANCE_CONTACT: batch[F.AFFORDANCE_CONTACT] + shift})
    assert not torch.allclose(features(batch), features(contact_only), atol=1e-3)
