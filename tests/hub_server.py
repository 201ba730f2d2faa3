"""A Hugging Face Hub-compatible HTTP server on loopback: the test double for the public Hub.

The machines cannot reach huggingface.co, so publishing is tested against this server, started by
the test on ``127.0.0.1``. It speaks the part of the Hub's HTTP API that ``huggingface_hub``'s
``create_repo``, ``upload_folder`` / ``upload_large_folder`` (preupload, Git LFS batch + basic
transfer, NDJSON commit), ``create_tag`` / ``delete_tag``, ``list_repo_refs``, ``repo_info``,
``validate-yaml`` and ``snapshot_download`` / ``hf_hub_download`` (``resolve`` with HEAD + GET) use,
for dataset repos and model repos (a published policy: the same endpoints without ``datasets/``),
and stores everything in memory. It is written by hand because no library ships such a server.

What it checks like the Hub does: a bearer token on every write (401 otherwise), repo ids, the card's
YAML metadata on ``validate-yaml``, LFS object hashes on upload, and that committed LFS files were
uploaded first. It can inject faults (``fail(kind, status, times)``) to exercise retries, and logs
every request (``requests``) for assertions.
"""

from __future__ import annotations

import base64
import hashlib
import json
import re
import threading
import time
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from urllib.parse import parse_qs, unquote, urlparse

import yaml

#: the key prefix of a model repo in ``HubState.repos`` (a dataset's key is its repo id)
MODEL = "model:"


def git_blob_sha1(data: bytes) -> str:
    return hashlib.sha1(b"blob %d\0" % len(data) + data).hexdigest()


@dataclass
class Repo:
    repo_id: str
    private: bool
    commits: dict[str, dict[str, tuple[str, str | None]]] = field(default_factory=dict)  # oid → path → (blob, lfs)
    branches: dict[str, str] = field(default_factory=dict)
    tags: dict[str, str] = field(default_factory=dict)

    def resolve(self, rev: str) -> str | None:
        if rev in self.branches:
            return self.branches[rev]
        if rev in self.tags:
            return self.tags[rev]
        return rev if rev in self.commits else None


class HubState:
    """Everything the server holds: repos, content-addressed blobs, the request log, faults."""

    def __init__(self, token: str):
        self.token = token
        self.repos: dict[str, Repo] = {}
        self.blobs: dict[str, bytes] = {}  # git sha1 (regular) or sha256 (LFS) → bytes
        self.requests: list[tuple[str, str, int]] = []
        self.faults: dict[str, list[int]] = {}
        self.lock = threading.Lock()

    def fail(self, kind: str, status: int, times: int = 1) -> None:
        """Answer the next ``times`` requests of ``kind`` with ``status``.

        Kinds: create, preupload, lfs, commit, tag, resolve."""
        self.faults.setdefault(kind, []).extend([status] * times)

    def files(self, repo_id: str, rev: str = "main") -> dict[str, bytes]:
        """The files of ``repo_id`` at ``rev``: path → content."""
        repo = self.repos[repo_id]
        return {p: self.blobs[b] for p, (b, _) in repo.commits[repo.resolve(rev)].items()}


class _Handler(BaseHTTPRequestHandler):
    protocol_version = "HTTP/1.1"
    server: _Server

    def log_message(self, *args) -> None:  # quiet: the request log is in HubState.requests
        pass

    # ------------------------------------------------------------------ plumbing
    @property
    def state(self) -> HubState:
        return self.server.state

    @property
    def endpoint(self) -> str:
        host, port = self.server.server_address[:2]
        return f"http://{host}:{port}"

    def _body(self) -> bytes:
        if self.headers.get("Transfer-Encoding", "").lower() == "chunked":
            out = b""
            while True:
                size = int(self.rfile.readline().strip(), 16)
                if size == 0:
                    self.rfile.readline()
                    return out
                out += self.rfile.read(size)
                self.rfile.readline()
        return self.rfile.read(int(self.headers.get("Content-Length") or 0))

    def _send(self, status: int, payload=None, headers: dict | None = None, body: bytes | None = None) -> None:
        data = body if body is not None else (b"" if payload is None else json.dumps(payload).encode())
        self.send_response(status)
        self.send_header("Content-Type", "application/json" if body is None else "application/octet-stream")
        for k, v in (headers or {}).items():
            self.send_header(k, v)
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        if self.command != "HEAD":
            self.wfile.write(data)
        self.state.requests.append((self.command, self.path, status))

    def _error(self, status: int, message: str, code: str | None = None) -> None:
        self._send(status, {"error": message}, {"X-Error-Code": code, "X-Error-Message": message} if code else None)

    def _authorized(self) -> bool:
        if self.headers.get("Authorization") == f"Bearer {self.state.token}":
            return True
        self._error(401, "Invalid credentials in Authorization header")
        return False

    def _fault(self, kind: str) -> bool:
        queue = self.state.faults.get(kind)
        if queue:
            status = queue.pop(0)
            self._send(status, {"error": f"injected {status} on {kind}"}, {"Retry-After": "0"})
            return True
        return False

    def _repo(self, repo_id: str) -> Repo | None:
        repo = self.state.repos.get(repo_id)
        if repo is None:
            self._error(404, f"Repository not found: {repo_id}", "RepoNotFound")
        return repo

    # ------------------------------------------------------------------ routing
    ROUTES = [
        ("POST", r"/api/repos/create", "create"),
        ("POST", r"/api/validate-yaml", "validate_yaml"),
        ("GET", r"/api/whoami-v2", "whoami"),
        ("POST", r"/api/datasets/(?P<repo>[^/]+/[^/]+)/preupload/(?P<rev>[^/]+)", "preupload"),
        ("POST", r"/api/datasets/(?P<repo>[^/]+/[^/]+)/commit/(?P<rev>[^/]+)", "commit"),
        ("POST", r"/api/datasets/(?P<repo>[^/]+/[^/]+)/tag/(?P<rev>[^/]+)", "create_tag"),
        ("DELETE", r"/api/datasets/(?P<repo>[^/]+/[^/]+)/tag/(?P<rev>[^/]+)", "delete_tag"),
        ("GET", r"/api/datasets/(?P<repo>[^/]+/[^/]+)/refs", "refs"),
        ("GET", r"/api/datasets/(?P<repo>[^/]+/[^/]+)(?:/revision/(?P<rev>[^/]+))?", "info"),
        ("POST", r"/datasets/(?P<repo>[^/]+/[^/]+)\.git/info/lfs/objects/batch", "lfs_batch"),
        ("PUT", r"/lfs-upload/(?P<oid>[0-9a-f]{64})", "lfs_put"),
        ("GET", r"/datasets/(?P<repo>[^/]+/[^/]+)/resolve/(?P<rev>[^/]+)/(?P<path>.+)", "resolve"),
        ("HEAD", r"/datasets/(?P<repo>[^/]+/[^/]+)/resolve/(?P<rev>[^/]+)/(?P<path>.+)", "resolve"),
        # model repos (a trained policy): the same endpoints without the ``datasets/`` prefix, their repos
        # kept apart from the datasets' (``MODEL`` prefixes their key)
        ("POST", r"/api/models/(?P<model>[^/]+/[^/]+)/preupload/(?P<rev>[^/]+)", "preupload"),
        ("POST", r"/api/models/(?P<model>[^/]+/[^/]+)/commit/(?P<rev>[^/]+)", "commit"),
        ("GET", r"/api/models/(?P<model>[^/]+/[^/]+)(?:/revision/(?P<rev>[^/]+))?", "info"),
        ("POST", r"/(?P<model>[^/]+/[^/]+)\.git/info/lfs/objects/batch", "lfs_batch"),
        ("GET", r"/(?P<model>[^/]+/[^/]+)/resolve/(?P<rev>[^/]+)/(?P<path>.+)", "resolve"),
        ("HEAD", r"/(?P<model>[^/]+/[^/]+)/resolve/(?P<rev>[^/]+)/(?P<path>.+)", "resolve"),
    ]

    def _dispatch(self) -> None:
        url = urlparse(self.path)
        for method, pattern, name in self.ROUTES:
            m = re.fullmatch(pattern, url.path)
            if method == self.command and m:
                args = {k: unquote(v) for k, v in m.groupdict().items() if v is not None}
                if "model" in args:
                    args["repo"] = MODEL + args.pop("model")
                with self.state.lock:
                    getattr(self, f"do_{name}")(parse_qs(url.query), **args)
                return
        self._error(404, f"no route for {self.command} {url.path}")

    do_GET = do_POST = do_PUT = do_DELETE = do_HEAD = _dispatch

    # ------------------------------------------------------------------ endpoints
    def do_create(self, query) -> None:
        body = json.loads(self._body())
        if self._fault("create") or not self._authorized():
            return
        kind = body.get("type") or "model"  # huggingface_hub sends no type for a model repo
        if kind not in ("dataset", "model"):
            return self._error(400, "this server hosts datasets and models only")
        name = f"{body['organization']}/{body['name']}"
        repo_id, url = (name, f"{self.endpoint}/datasets/{name}") if kind == "dataset" else \
            (MODEL + name, f"{self.endpoint}/{name}")
        if repo_id in self.state.repos:  # the Hub's 409 names the existing repo's url too
            return self._send(409, {"error": f"You already created this {kind} repo", "url": url})
        repo = Repo(repo_id, bool(body.get("private")))
        root = hashlib.sha1(repo_id.encode()).hexdigest()
        repo.commits[root] = {}
        repo.branches["main"] = root
        self.state.repos[repo_id] = repo
        self._send(200, {"url": url, "name": name})

    def do_whoami(self, query) -> None:
        if self._authorized():
            self._send(200, {"type": "user", "name": "loopback", "auth": {"accessToken": {"role": "write"}}})

    def do_validate_yaml(self, query) -> None:
        content = json.loads(self._body())["content"]
        m = re.match(r"^---\n(.*?)\n---\n", content, re.S)
        if not m:
            return self._send(400, {"error": "README.md has no YAML metadata block"})
        try:
            meta = yaml.safe_load(m.group(1)) or {}
        except yaml.YAMLError as exc:
            return self._send(400, {"error": f"invalid YAML: {exc}"})
        if not isinstance(meta, dict):
            return self._send(400, {"error": "YAML metadata is not a mapping"})
        for key, kind in (("tags", list), ("task_categories", list), ("license", str)):
            if key in meta and not isinstance(meta[key], kind):
                return self._send(400, {"error": f'"{key}" must be a {kind.__name__}'})
        self._send(200, {"warnings": []})

    def do_info(self, query, repo: str, rev: str = "main") -> None:
        r = self._repo(repo)
        if r is None:
            return
        oid = r.resolve(rev)
        if oid is None:
            return self._error(404, f"Revision not found: {rev}", "RevisionNotFound")
        files = r.commits[oid]
        self._send(200, {"id": repo.removeprefix(MODEL), "sha": oid, "private": r.private, "xetEnabled": False,
                         "siblings": [{"rfilename": p, "size": len(self.state.blobs[b])} for p, (b, _) in
                                      sorted(files.items())]})

    def do_refs(self, query, repo: str) -> None:
        r = self._repo(repo)
        if r is not None:
            ref = lambda kind, n, o: {"name": n, "ref": f"refs/{kind}/{n}", "targetCommit": o}  # noqa: E731
            self._send(200, {"branches": [ref("heads", n, o) for n, o in r.branches.items()],
                             "tags": [ref("tags", n, o) for n, o in r.tags.items()], "converts": []})

    def do_preupload(self, query, repo: str, rev: str) -> None:
        body = json.loads(self._body())
        if self._fault("preupload") or not self._authorized() or (r := self._repo(repo)) is None:
            return
        current = r.commits[r.resolve(rev) or r.branches["main"]]
        out = []
        for f in body["files"]:
            sample = base64.b64decode(f["sample"])
            lfs = f["size"] > 1_000_000 or b"\0" in sample  # the Hub's rule: binary or big files go to LFS
            have = current.get(f["path"])
            oid = None if have is None else (have[1] if lfs else have[0])
            out.append({"path": f["path"], "uploadMode": "lfs" if lfs else "regular", "shouldIgnore": False,
                        "oid": oid})
        self._send(200, {"files": out})

    def do_lfs_batch(self, query, repo: str) -> None:
        body = json.loads(self._body())
        if self._fault("lfs") or not self._authorized() or self._repo(repo) is None:
            return
        objects = []
        for o in body["objects"]:
            entry = {"oid": o["oid"], "size": o["size"]}
            if o["oid"] not in self.state.blobs:
                entry["actions"] = {"upload": {"href": f"{self.endpoint}/lfs-upload/{o['oid']}", "header": {}}}
            objects.append(entry)
        self._send(200, {"transfer": "basic", "objects": objects})

    def do_lfs_put(self, query, oid: str) -> None:
        data = self._body()
        if hashlib.sha256(data).hexdigest() != oid:
            return self._error(400, "LFS object does not match its oid")
        self.state.blobs[oid] = data
        self._send(200, {})

    def do_commit(self, query, repo: str, rev: str) -> None:
        lines = [json.loads(line) for line in self._body().splitlines() if line.strip()]
        if self._fault("commit") or not self._authorized() or (r := self._repo(repo)) is None:
            return
        if rev not in r.branches:
            return self._error(404, f"Revision not found: {rev}", "RevisionNotFound")
        files = dict(r.commits[r.branches[rev]])
        header = {}
        for item in lines:
            key, v = item["key"], item["value"]
            if key == "header":
                header = v
            elif key == "file":
                data = base64.b64decode(v["content"])
                sha = git_blob_sha1(data)
                self.state.blobs[sha] = data
                files[v["path"]] = (sha, None)
            elif key == "lfsFile":
                if v["oid"] not in self.state.blobs:
                    return self._error(422, f"LFS file {v['path']} was not uploaded", "EntryNotFound")
                files[v["path"]] = (v["oid"], v["oid"])
            elif key == "deletedFile":
                files.pop(v["path"], None)
        oid = hashlib.sha1(json.dumps([r.branches[rev], header, sorted(files.items())]).encode()
                           + str(time.time_ns()).encode()).hexdigest()
        r.commits[oid] = files
        r.branches[rev] = oid
        url = f"{self.endpoint}/{repo.removeprefix(MODEL)}" if repo.startswith(MODEL) else \
            f"{self.endpoint}/datasets/{repo}"
        self._send(200, {"commitUrl": f"{url}/commit/{oid}", "commitOid": oid,
                         "success": True})

    def do_create_tag(self, query, repo: str, rev: str) -> None:
        body = json.loads(self._body())
        if self._fault("tag") or not self._authorized() or (r := self._repo(repo)) is None:
            return
        if body["tag"] in r.tags:
            return self._error(409, f"Tag {body['tag']} already exists")
        oid = r.resolve(rev)
        if oid is None:
            return self._error(404, f"Revision not found: {rev}", "RevisionNotFound")
        r.tags[body["tag"]] = oid
        self._send(200, {})

    def do_delete_tag(self, query, repo: str, rev: str) -> None:
        self._body()
        if not self._authorized() or (r := self._repo(repo)) is None:
            return
        if r.tags.pop(rev, None) is None:
            return self._error(404, f"Tag not found: {rev}", "RevisionNotFound")
        self._send(200, {})

    def do_resolve(self, query, repo: str, rev: str, path: str) -> None:
        if self._fault("resolve") or (r := self._repo(repo)) is None:
            return
        if r.private and not self._authorized():
            return
        oid = r.resolve(rev)
        if oid is None:
            return self._error(404, f"Revision not found: {rev}", "RevisionNotFound")
        if path not in r.commits[oid]:
            return self._error(404, f"Entry not found: {path}", "EntryNotFound")
        blob, lfs = r.commits[oid][path]
        data = self.state.blobs[blob]
        headers = {"X-Repo-Commit": oid, "ETag": f'"{blob}"'}
        if lfs:
            headers.update({"X-Linked-Etag": f'"{lfs}"', "X-Linked-Size": str(len(data))})
        self._send(200, headers=headers, body=data)


class _Server(ThreadingHTTPServer):
    daemon_threads = True

    def __init__(self, state: HubState):
        super().__init__(("127.0.0.1", 0), _Handler)
        self.state = state


class LoopbackHub:
    """Start with ``with LoopbackHub(token) as hub:``; ``hub.endpoint`` is the ``HF_ENDPOINT`` to use."""

    def __init__(self, token: str):
        self.state = HubState(token)
        self._server = _Server(self.state)
        self._thread = threading.Thread(target=self._server.serve_forever, daemon=True)

    @property
    def endpoint(self) -> str:
        host, port = self._server.server_address[:2]
        return f"http://{host}:{port}"

    def __enter__(self) -> LoopbackHub:
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._server.shutdown()
        self._server.server_close()
