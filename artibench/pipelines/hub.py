"""Uploading a staged folder to a Hugging Face Hub, with LeRobot's conventions and retries.

The endpoint is ``huggingface_hub``'s (``HF_ENDPOINT`` honoured, so a self-hosted hub works) and the
token comes from the usual place (``HF_TOKEN``, or the file ``hf auth login`` writes). The token is
never passed around, printed, stored or put into a config here: ``huggingface_hub`` reads it itself.

LeRobot's ``push_to_hub`` conventions are followed step by step — create the dataset repo
(``exist_ok``), upload the folder (``upload_large_folder`` for big ones), tag the commit with the
codebase version (``v3.0``, deleting an older tag of that name first) — except that the card is the
folder's own ``README.md`` (built by ``datasets/card.py`` on LeRobot's template), uploaded in the
same commit instead of replaced by LeRobot's generic one.

Rate limits (HTTP 429) and transient server errors (5xx) are retried with exponential backoff,
honouring ``Retry-After``; every step is idempotent on the Hub (unchanged files are skipped).
"""

from __future__ import annotations

import contextlib
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TypeVar

import requests
from huggingface_hub import HfApi, constants, get_token
from huggingface_hub.errors import HfHubHTTPError, RevisionNotFoundError

T = TypeVar("T")
RETRY_STATUS = (429, 500, 502, 503, 504)
#: the Hub's limits (https://huggingface.co/docs/hub/storage-limits): files per folder, per repo
MAX_FILES_PER_FOLDER = 10_000
MAX_FILES_PER_REPO = 100_000


@dataclass(frozen=True)
class UploadResult:
    url: str
    commit_oid: str
    tag: str | None
    method: str  # upload_folder | upload_large_folder
    retries: int


class HubError(RuntimeError):
    """An upload step failed for good; the message names the step, the endpoint and the status."""


def endpoint() -> str:
    return constants.ENDPOINT


def require_token() -> None:
    """Raise HubError unless a token is available in the usual place (its value is never shown)."""
    if not get_token():
        raise HubError("no Hugging Face token: set HF_TOKEN or run `hf auth login` (the token is read from "
                       "there by huggingface_hub and never stored by artibench)")


class Retrier:
    """Runs a Hub call, retrying rate limits and transient errors; counts the retries it made."""

    def __init__(self, retries: int, wait_s: float, log: Callable[[str], None]):
        self.retries, self.wait_s, self.log, self.count = retries, wait_s, log, 0

    def __call__(self, what: str, fn: Callable[[], T]) -> T:
        for attempt in range(self.retries + 1):
            try:
                return fn()
            except (requests.ConnectionError, requests.Timeout) as exc:  # no HTTP answer at all
                if attempt == self.retries:
                    raise HubError(f"{what}: cannot reach {endpoint()} ({type(exc).__name__}); check the network or "
                                   "HF_ENDPOINT. Nothing was published; the staged upload is kept") from None
                self.count += 1
                self.log(f"{what}: {type(exc).__name__}, retry {attempt + 1}/{self.retries} in "
                         f"{self.wait_s * 2**attempt:.1f} s")
                time.sleep(self.wait_s * 2**attempt)
            except HfHubHTTPError as exc:
                status = exc.response.status_code if exc.response is not None else None
                if status == 401:
                    raise HubError(f"{what}: {endpoint()} refused the token (HTTP 401): check HF_TOKEN / "
                                   "`hf auth login`") from None
                if status not in RETRY_STATUS or attempt == self.retries:
                    first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
                    raise HubError(f"{what} failed on {endpoint()} (HTTP {status}): {first}") from None
                after = exc.response.headers.get("Retry-After") if exc.response is not None else None
                delay = float(after) if after and after.replace(".", "", 1).isdigit() else self.wait_s * 2**attempt
                self.count += 1
                self.log(f"{what}: HTTP {status}, retry {attempt + 1}/{self.retries} in {delay:.1f} s")
                time.sleep(delay)
        raise AssertionError("unreachable")


def upload_dataset(folder: Path, repo_id: str, private: bool, large: bool, tag: str | None, message: str,
                   retries: int, wait_s: float, log: Callable[[str], None], repo_type: str = "dataset") -> UploadResult:
    """Create ``repo_id`` (a ``repo_type`` repo: a dataset, or a model for a policy), upload ``folder``
    to ``main`` and tag the commit.

    Args:
        folder: the staged folder (its ``README.md`` is the card).
        large: use ``upload_large_folder`` (resumable, many commits) instead of one ``upload_folder`` commit.
        tag: the tag to (re)point at the new commit, e.g. LeRobot's ``CODEBASE_VERSION``; None for none.
    """
    require_token()
    api = HfApi()
    retry = Retrier(retries, wait_s, log)
    url = retry("create repo", lambda: api.create_repo(repo_id, repo_type=repo_type, private=private, exist_ok=True))
    if large:
        retry("upload (large folder)", lambda: api.upload_large_folder(
            repo_id=repo_id, folder_path=folder, repo_type=repo_type, private=private,
            ignore_patterns=[".cache/**"], print_report=False))
        oid = retry("read the new commit", lambda: api.repo_info(repo_id, repo_type=repo_type, revision="main").sha)
    else:
        info = retry("upload", lambda: api.upload_folder(repo_id=repo_id, folder_path=folder, repo_type=repo_type,
                                                         commit_message=message, ignore_patterns=[".cache/**"]))
        oid = info.oid
    if tag:
        def retag() -> None:
            with contextlib.suppress(RevisionNotFoundError):
                api.delete_tag(repo_id, tag=tag, repo_type=repo_type)
            api.create_tag(repo_id, tag=tag, revision=oid, repo_type=repo_type)
        retry(f"tag {tag}", retag)
    return UploadResult(str(url), oid, tag, "upload_large_folder" if large else "upload_folder", retry.count)


def folder_limits(folder: Path) -> list[str]:
    """Problems with the Hub's file-count limits in a staged folder (per folder and per repo)."""
    per_dir: dict[Path, int] = {}
    total = 0
    for p in folder.rglob("*"):
        if p.is_file() and ".cache" not in p.relative_to(folder).parts:
            per_dir[p.parent] = per_dir.get(p.parent, 0) + 1
            total += 1
    out = [f"{d.relative_to(folder) or '.'}: {n} files, over the Hub's {MAX_FILES_PER_FOLDER} per folder"
           for d, n in per_dir.items() if n > MAX_FILES_PER_FOLDER]
    if total > MAX_FILES_PER_REPO:
        out.append(f"{total} files, over the Hub's {MAX_FILES_PER_REPO} per repository")
    return out
