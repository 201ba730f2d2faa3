"""`artibench publish`: the dry run stages exactly the upload and a card that validates; the upload
goes to a Hub-compatible server on loopback (``tests/hub_server.py``, not the public Hub) through the
real CLI and ``huggingface_hub``; a download from it loads with the stock LeRobot loader."""

import hashlib
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pyarrow.parquet as pq
import pytest
from huggingface_hub import DatasetCard, constants

from artibench.agent.registry import PolicyAgentConfig
from artibench.datasets.card import check_card
from artibench.datasets.provenance import lock_sha256
from artibench.datasets.root import DataRoot, read_manifest
from artibench.models.checkpoint import resolve_checkpoint
from artibench.pipelines import publications
from artibench.pipelines.hub import HubError
from artibench.pipelines.publish import PublishConfig, publish
from tests.hub_server import LoopbackHub

NAME = "quickstart/open_drawer"
TOKEN = "hf_loopbackSECRETtoken0123456789"


def _env(hub: LoopbackHub, tmp: Path, token: str | None = TOKEN) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith("HF_")}
    env.update(HF_ENDPOINT=hub.endpoint, HF_HUB_OFFLINE="0", HF_HOME=str(tmp / "hf-home"),
               HF_HUB_DISABLE_PROGRESS_BARS="1")
    if token:
        env["HF_TOKEN"] = token
    return env


def _publish_cli(env: dict, home: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "artibench.cli", "publish", *args, "--home", str(home),
                           "--retry-wait", "0.01", "--no-progress"], env=env, capture_output=True, text=True,
                          timeout=300)


def _files_under(folder: Path) -> set[str]:
    return {p.relative_to(folder).as_posix() for p in folder.rglob("*")
            if p.is_file() and ".cache" not in p.relative_to(folder).parts}


def _assert_token_nowhere(token: str, *places) -> None:
    needle = token.encode()
    for place in places:
        if isinstance(place, str):
            assert token not in place
            continue
        for p in Path(place).rglob("*"):
            if p.is_file():
                assert needle not in p.read_bytes(), f"the token leaked into {p}"


def test_every_commit_writes_the_card_publish_would_upload_into_the_datasets_folder(home):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    folder = DataRoot(home).dataset_path(NAME)
    local = (folder / "README.md").read_text()
    assert check_card(local) == []
    s = publish(PublishConfig(NAME, repo_id="org/drawers", dry_run=True, sidecars_per_chunk=1, home=home,
                              progress=False))
    staged = (s.staged / "README.md").read_text()

    def section(text: str, heading: str) -> str:
        return text.split(heading, 1)[1].split("\n### ", 1)[0]

    for heading in ("### Levels, tasks and variations", "### Lineage", "### How it was generated"):
        assert section(local, heading) == section(staged, heading), heading  # the same card, repo id aside
    assert "`sidecars/<uid>.mcap`" in local and "`sidecars/chunk-XXX/<uid>.mcap`" in staged
    assert DatasetCard(local).data.to_dict()["artibench"]["lock_sha256"] == lock_sha256()
    # its loader line, as written, loads the folder with the stock loader
    (line,) = [x for x in local.splitlines() if x.startswith("ds = LeRobotDataset(")]
    ns: dict = {"LeRobotDataset": LeRobotDataset}
    exec(line, ns)
    assert ns["ds"].num_episodes == len(read_manifest(folder.resolve()))


def test_dry_run_stages_exactly_the_upload_with_a_valid_card(home):
    s = publish(PublishConfig(NAME, repo_id="org/drawers", dry_run=True, sidecars_per_chunk=1, home=home,
                              progress=False))
    src = DataRoot(home).dataset_path(NAME).resolve()
    records = read_manifest(src)
    lerobot = {f for f in _files_under(src) if not f.startswith(("sidecars/", "artibench/"))}
    chunks = {f"sidecars/chunk-{i:03d}/{r.uid}.mcap" for i, r in enumerate(records)}
    assert _files_under(s.staged) == lerobot | chunks | {
        "README.md", "artibench/episodes.jsonl", "artibench/provenance.json"}
    assert s.staged == home / "publish" / "org__drawers" and s.dry_run and s.files == len(_files_under(s.staged))
    staged = read_manifest(s.staged)
    for r in staged:  # the sidecar paths point into the chunks and the bytes are the catalog's
        assert hashlib.sha256((s.staged / r.sidecar_path).read_bytes()).hexdigest() == r.sidecar_sha256
    text = (s.staged / "README.md").read_text()
    assert check_card(text) == []
    card = DatasetCard(text)
    meta = card.data.to_dict()
    assert "LeRobot" in meta["tags"] and meta["task_categories"] == ["robotics"]
    assert meta["license"] == "apache-2.0"
    assert meta["configs"][0]["data_files"] == "data/*/*.parquet"
    assert meta["artibench"]["levels"]["L0"]["episodes"] == len(records)
    assert meta["artibench"]["predicates"] == ["prismatic_open@1"]
    assert meta["artibench"]["code_version"].startswith("0.1.0")
    assert "artibench generate --task open_drawer --episodes 2" in card.text
    assert 'LeRobotDataset("org/drawers")' in card.text
    with DataRoot(home).catalog(read_only=True) as c:
        assert publications.of(c) == []  # a dry run publishes nothing


def test_publish_uploads_retries_tags_and_the_download_loads(home, tmp_path):
    with LoopbackHub(TOKEN) as hub:
        bad = _publish_cli(_env(hub, tmp_path, token="hf_wrong"), home, NAME, "--repo-id", "org/drawers")
        assert bad.returncode == 2 and "refused the token (HTTP 401)" in bad.stderr
        assert "hf_wrong" not in bad.stdout + bad.stderr

        hub.state.fail("commit", 429)  # the Hub's rate limit, once
        env = _env(hub, tmp_path)
        ok = _publish_cli(env, home, NAME, "--repo-id", "org/drawers", "--sidecars-per-chunk", "1")
        assert ok.returncode == 0, ok.stderr
        assert "tag v3.0" in ok.stdout and "1 retries" in ok.stdout
        assert [s for m, p, s in hub.state.requests if "/commit/" in p] == [429, 200]
        repo = hub.state.repos["org/drawers"]
        assert repo.tags["v3.0"] == repo.branches["main"]
        staged = home / "publish" / "org__drawers"
        remote = hub.state.files("org/drawers")
        assert set(remote) == _files_under(staged)
        assert remote["README.md"] == (staged / "README.md").read_bytes()
        with DataRoot(home).catalog(read_only=True) as c:
            (pub,) = publications.of(c, NAME)
            (run,) = c.query("SELECT status FROM runs WHERE kind = 'publish' ORDER BY started_at DESC LIMIT 1")
        assert (pub["repo_id"], pub["endpoint"], pub["tag"]) == ("org/drawers", hub.endpoint, "v3.0")
        assert pub["commit_oid"] == repo.branches["main"] and run == ("finished",)

        again = _publish_cli(env, home, NAME, "--repo-id", "org/drawers", "--sidecars-per-chunk", "1")
        assert again.returncode == 0 and repo.branches["main"] == pub["commit_oid"]  # nothing changed: no commit

        dl = tmp_path / "download"
        code = ("import json, sys\nfrom lerobot.datasets.lerobot_dataset import LeRobotDataset\n"
                f"ds = LeRobotDataset('org/drawers', root={str(dl)!r})\n"
                "x = ds[len(ds) - 1]\n"
                "print(json.dumps({'frames': len(ds), 'episodes': ds.num_episodes, 'revision': ds.revision,"
                " 'image': list(x['observation.images.front'].shape)}))")
        got = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=300)
        assert got.returncode == 0, got.stderr
        _assert_token_nowhere(TOKEN, ok.stdout + ok.stderr + again.stdout + again.stderr, home)
    loaded = json.loads(got.stdout.strip().splitlines()[-1])
    records = read_manifest(dl)
    stored = [r for r in records if r.episode_index is not None]
    assert loaded == {"frames": sum(r.frames for r in stored), "episodes": len(stored), "revision": "v3.0",
                      "image": [3, 128, 128]}
    for r in records:  # the sidecars came along, intact
        assert hashlib.sha256((dl / r.sidecar_path).read_bytes()).hexdigest() == r.sidecar_sha256
    assert check_card((dl / "README.md").read_text()) == []


def test_results_are_published_and_linked_from_the_cards(trained, tmp_path):
    from artibench.pipelines.evaluate import EvalConfig, evaluate

    home = tmp_path / "home"
    shutil.copytree(trained.parent.parent, home, symlinks=True)
    evaluate(EvalConfig(agent=PolicyAgentConfig(checkpoint=home / "runs" / "r"), levels=("L1",), seeds=1, episodes=1,
                        only=("open_drawer/drawer/middle",), max_steps=8, run_id="evr", home=home,
                        wandb_mode="disabled", progress=False))
    with LoopbackHub(TOKEN) as hub:
        env = _env(hub, tmp_path)
        first = _publish_cli(env, home, NAME, "--repo-id", "org/demos")
        assert first.returncode == 0, first.stderr
        res = _publish_cli(env, home, "--results", "evr", "--repo-id", "org/evr", "--large-folder", "always")
        assert res.returncode == 0, res.stderr
        assert "via upload_large_folder" in res.stdout
        files = hub.state.files("org/evr")
        card = DatasetCard(files["README.md"].decode())
        assert f"{hub.endpoint}/datasets/org/demos" in card.text  # the training dataset, published before
        assert card.data.to_dict()["configs"][0]["data_files"] == "results/episodes.parquet"
        (tmp_path / "ep.parquet").write_bytes(files["results/episodes.parquet"])
        rows = pq.read_table(tmp_path / "ep.parquet").to_pylist()
        assert [(r["level"], r["success"], r["agent"], r["failed_step"]) for r in rows] == [("L1", False, "policy", 7)]
        assert "| L1 |" in files["results/results.md"].decode()

        linked = _publish_cli(env, home, NAME, "--repo-id", "org/demos", "--results", "evr")
        assert linked.returncode == 0, linked.stderr
        text = hub.state.files("org/demos")["README.md"].decode()
        assert "#### Run `evr`" in text and f"{hub.endpoint}/datasets/org/evr" in text


def test_a_missing_token_stops_before_anything_is_written(home, tmp_path, monkeypatch):
    monkeypatch.delenv("HF_TOKEN", raising=False)
    monkeypatch.setattr(constants, "HF_TOKEN_PATH", str(tmp_path / "no-token"))
    monkeypatch.setattr(constants, "HF_STORED_TOKENS_PATH", str(tmp_path / "no-tokens"))
    with pytest.raises(HubError, match="no Hugging Face token: set HF_TOKEN"):
        publish(PublishConfig(NAME, repo_id="org/drawers", home=home, progress=False))
    assert not (home / "publish").exists()


def test_results_of_an_unknown_run_are_refused(home):
    with pytest.raises(KeyError, match="not an evaluation run"):
        publish(PublishConfig(results=("nope",), repo_id="org/r", dry_run=True, home=home, progress=False))
    with pytest.raises(FileNotFoundError, match="no dataset 'none/such'"):
        publish(PublishConfig("none/such", repo_id="org/r", dry_run=True, home=home, progress=False))
    with pytest.raises(ValueError, match="exactly one --results"):
        PublishConfig(repo_id="org/r")


def test_a_suite_split_carries_its_manifest_and_a_changed_manifest_is_named(tmp_path):
    from artibench.pipelines.generate import GenerateConfig, generate
    from tests.conftest import N_POINTS

    home = tmp_path / "home"
    generate(GenerateConfig(suite="artibench-s", split="train", episodes_per_variation=1,
                            only=("close_drawer/drawer/top",), home=home, n_points=N_POINTS, progress=False))
    s = publish(PublishConfig("artibench-s/train", repo_id="org/s-train", dry_run=True, home=home, progress=False))
    on_disk = home / "splits" / "artibench-s" / "seed-0-n1" / "manifest.csv"
    assert (s.staged / "artibench" / "splits" / "manifest.csv").read_bytes() == on_disk.read_bytes()
    meta = DatasetCard((s.staged / "README.md").read_text()).data.to_dict()["artibench"]
    assert meta["manifest_sha256"] == hashlib.sha256(on_disk.read_bytes()).hexdigest()
    assert (meta["suite"], meta["role"], meta["split_seed"]) == ("artibench-s", "train", 0)
    on_disk.write_bytes(on_disk.read_bytes().replace(b"close_drawer/drawer/top", b"close_drawer/drawer/tops", 1))
    shutil.rmtree(home / "publish")
    with pytest.raises(ValueError, match="no longer matches suite 'artibench-s'"):
        publish(PublishConfig("artibench-s/train", repo_id="org/s-train", dry_run=True, home=home, progress=False))
    assert not (home / "publish").exists()


def test_the_card_is_byte_identical_across_processes(home):
    """Identical data gives an identical card whatever the hash seed (else re-publishing would commit)."""
    code = ("import sys\nfrom artibench.pipelines.publish import PublishConfig, publish\n"
            "s = publish(PublishConfig('quickstart/open_drawer', repo_id='org/c', dry_run=True, home=sys.argv[1],"
            " progress=False))\nsys.stdout.write((s.staged / 'README.md').read_text())")
    cards = [subprocess.run([sys.executable, "-c", code, str(home)], capture_output=True, text=True, timeout=300,
                            env={**os.environ, "PYTHONHASHSEED": seed}) for seed in ("1", "2", "3")]
    assert all(c.returncode == 0 for c in cards), cards[0].stderr
    assert len({c.stdout for c in cards}) == 1 and cards[0].stdout.startswith("---\n")


def test_an_unreachable_endpoint_is_one_line_and_keeps_the_staged_upload(home, tmp_path):
    import socket
    from types import SimpleNamespace

    with socket.socket() as s:  # a loopback port that nothing listens on once this block ends
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    env = _env(SimpleNamespace(endpoint=f"http://127.0.0.1:{port}"), tmp_path)
    out = _publish_cli(env, home, NAME, "--repo-id", "org/drawers", "--retries", "1")
    assert out.returncode == 2 and "Traceback" not in out.stderr, out.stderr
    (line,) = [ln for ln in out.stderr.splitlines() if ln.startswith("artibench: error:")]
    assert f"cannot reach http://127.0.0.1:{port}" in line and "Nothing was published" in line
    assert list((home / "publish").iterdir())  # what was staged stays for the next try


def _eval_cli(env: dict, home: Path, checkpoint: str, run_id: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "artibench.cli", "eval", "policy", "--checkpoint", checkpoint,
                           "--levels", "L1", "--only", "open_drawer/drawer/middle", "--seeds", "1", "--episodes", "1",
                           "--max-steps", "8", "--run-id", run_id, "--workers", "1", "--home", str(home),
                           "--wandb-mode", "disabled", "--no-progress"],
                          env=env, capture_output=True, text=True, timeout=600)


def _actions(home: Path, run_id: str):
    import numpy as np

    (path,) = (home / "datasets" / "eval" / run_id / "data").rglob("*.parquet")
    return np.stack(pq.read_table(path).column("action").to_numpy(zero_copy_only=False))


def test_a_trained_policy_round_trips_through_the_hub_as_a_model_repo(trained, tmp_path):
    from huggingface_hub import ModelCard

    home = tmp_path / "home"
    shutil.copytree(trained.parent.parent, home, symlinks=True)
    with LoopbackHub(TOKEN) as hub:
        env = _env(hub, tmp_path)
        ok = _publish_cli(env, home, "--checkpoint", "r", "--repo-id", "org/policy")
        assert ok.returncode == 0, ok.stderr
        assert "published model r → org/policy" in ok.stdout
        remote = hub.state.files("model:org/policy")
        assert {"model.safetensors", "config.json", "train_config.json", "README.md"} <= set(remote)
        assert "org/policy" not in hub.state.repos  # a model repo, not a dataset repo
        card = ModelCard(remote["README.md"].decode())
        meta = card.data.to_dict()
        assert meta["library_name"] == "artibench" and "robotics" in meta["tags"]
        assert meta["artibench"]["run_id"] == "r" and meta["artibench"]["step"] == 3
        assert "artibench eval policy --checkpoint hf:org/policy" in card.text
        for f in ("config.json", "train_config.json"):  # no machine's folders in what is published
            assert str(home).encode() not in remote[f] and str(trained.parent.parent).encode() not in remote[f]
        with DataRoot(home).catalog(read_only=True) as c:
            (pub,) = publications.of(c, "r")
        assert (pub["kind"], pub["repo_id"], pub["source_version"]) == ("model", "org/policy", "step-00000003")
        # evaluated from the Hub and from the local run: the same episode, the same actions
        hub_run = _eval_cli(env, home, "hf:org/policy", "from-hub")
        assert hub_run.returncode == 0, hub_run.stderr
        missing = _eval_cli(env, home, "hf:org/nope", "nope")
        assert missing.returncode != 0 and "hf:org/nope: the model repo 'org/nope' cannot be downloaded" in \
            missing.stderr
        # and trained on from the Hub: a new run starts from the published weights
        tuned = subprocess.run([sys.executable, "-m", "artibench.cli", "train", "--init-from", "hf:org/policy",
                                "--steps", "1", "--batch-size", "4", "--num-workers", "0", "--run-id", "tuned",
                                "--home", str(home), "--wandb-mode", "disabled", "--no-progress"],
                               env=env, capture_output=True, text=True, timeout=600)
        assert tuned.returncode == 0, tuned.stderr
        stored = json.loads((home / "runs" / "tuned" / "train_config.json").read_text())
        assert stored["train"]["init_from"] == "hf:org/policy"
        assert stored["model"] == json.loads((resolve_checkpoint(home / "runs" / "r") / "config.json").read_text())[
            "model"]
    local = _eval_cli(env, home, str(home / "runs" / "r"), "from-run")
    assert local.returncode == 0, local.stderr
    hub_actions, local_actions = _actions(home, "from-hub"), _actions(home, "from-run")
    assert hub_actions.shape == local_actions.shape and len(hub_actions) > 0
    assert (hub_actions == local_actions).all()
