"""Nothing is fetched from the Hugging Face Hub behind the user's back; what the user names is.

``default_offline`` sets ``HF_HUB_OFFLINE=1`` unless the user set it (LeRobot then only reads local
roots). ``named_download`` lifts that default for one download the user asked for by name (a
published policy, ``--checkpoint hf:<org>/<name>``); a user who set ``HF_HUB_OFFLINE=1`` themselves
keeps it, and only the cache answers.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from contextlib import contextmanager

#: the user's own choice (the environment before ArtiBench set its default), None where they made none
USER_OFFLINE = os.environ.get("HF_HUB_OFFLINE") or os.environ.get("TRANSFORMERS_OFFLINE")


def default_offline() -> None:
    os.environ.setdefault("HF_HUB_OFFLINE", "1")


@contextmanager
def named_download() -> Iterator[None]:
    """Online for the duration, unless the user asked for offline mode themselves."""
    from huggingface_hub import constants
    from huggingface_hub.utils import reset_sessions

    if USER_OFFLINE is not None or not constants.HF_HUB_OFFLINE:
        yield
        return
    constants.HF_HUB_OFFLINE = False
    reset_sessions()  # its HTTP sessions were made offline
    try:
        yield
    finally:
        constants.HF_HUB_OFFLINE = True
        reset_sessions()
