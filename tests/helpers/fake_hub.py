"""FakeHub: a local stand-in for the Hugging Face Hub, for tests only (production never imports it).

The Hub is unreachable from the test machines, so this serves, on 127.0.0.1 in a thread, the
HTTP endpoints that the real ``huggingface_hub`` client calls when legible-il pushes and pulls:
repo create and info, refs, branches and tags, pre-upload, the Git LFS batch API with the
*basic* transfer (PUT the blob, then verify), NDJSON commits, recursive tree listing and file
resolve (200 with ETag for regular files, a 302 to the LFS blob with X-Linked-Etag and
X-Linked-Size for LFS files, Range requests honoured), and card YAML validation. The real
client is pointed at it through ``HF_ENDPOINT``.

What it does not implement, honestly: Xet storage. The client uploads through Xet whenever
``hf_xet`` is installed (huggingface_hub decides that client-side, without asking the server),
so the tests set ``HF_HUB_DISABLE_XET``, which sends uploads through the LFS path implemented
here; downloads take plain HTTP because no response carries Xet headers. Also absent: pull
requests, gated repos, pagination of long trees, rate limits.

Auth follows the real Hub: ``Authorization: Bearer TOKEN``; an unknown token is 401 "Invalid
credentials in Authorization header"; a private or missing repo read without the owner's token
is 401 with X-Error-Code RepoNotFound (404 with a valid token); writing outside one's namespace
is 403.
"""

from __future__ import annotations

import base64
import contextlib
import hashlib
import json
import re
import socket
import threading
import time
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any
from urllib.parse import parse_qs, unquote, urlsplit

import yaml

__all__ = ["FakeHub"]

_LFS_SUFFIXES = (".parquet", ".mp4", ".safetensors", ".bin", ".png", ".pt")
# A repo in the web and git URLs: models have no prefix, datasets and spaces do.
_GIT_REPO = r"(?P<rtype>datasets/|spaces/)?(?P<repo>[^/]+/[^/]+)"
_PLURAL = {"datasets": "dataset", "models": "model", "spaces": "space"}


def _git_blob_sha(content: bytes) -> str:
    return hashlib.sha1(b"blob %d\0" % len(content) + content).hexdigest()


@dataclass
class _File:
    content: bytes | None = None
    """Regular file content; None for an LFS file."""
    lfs_oid: str | None = None
    lfs_size: int = 0

    @property
    def pointer(self) -> bytes:
        return (
            f"version https://git-lfs.github.com/spec/v1\noid sha256:{self.lfs_oid}\n"
            f"size {self.lfs_size}\n"
        ).encode()

    @property
    def blob_id(self) -> str:
        return _git_blob_sha(self.content if self.content is not None else self.pointer)

    @property
    def size(self) -> int:
        return len(self.content) if self.content is not None else self.lfs_size


@dataclass
class _Commit:
    sha: str
    files: dict[str, _File]
    parent: str | None
    message: str


@dataclass
class _Repo:
    repo_type: str
    repo_id: str
    private: bool
    commits: dict[str, _Commit] = field(default_factory=dict)
    branches: dict[str, str] = field(default_factory=dict)
    tags: dict[str, str] = field(default_factory=dict)

    def resolve(self, revision: str) -> _Commit | None:
        rev = unquote(revision)
        sha = self.branches.get(rev) or self.tags.get(rev)
        if sha is None and re.fullmatch(r"[0-9a-f]{40}", rev) and rev in self.commits:
            sha = rev
        return self.commits.get(sha) if sha else None


class _HTTPError(Exception):
    def __init__(self, status: int, message: str, code: str | None = None) -> None:
        super().__init__(message)
        self.status, self.message, self.code = status, message, code


class FakeHub:
    """A Hub stand-in on 127.0.0.1. ``start()`` binds a free port and serves in a thread.

    ``tokens`` maps an access token to its user name. ``drop_downloads`` maps a file path in
    a repo to how many downloads of it are cut off half-way (the connection is closed after
    half the bytes, as a flaky network does); -1 cuts every one. ``refuse_uploads`` is how
    many commits that add or change files are answered 500 (storage failing mid-upload, as the
    Hub sometimes answers); -1 refuses every one. Commits that only delete still go through.
    """

    def __init__(self, tokens: dict[str, str] | None = None) -> None:
        self.tokens = dict(tokens or {})
        self.repos: dict[tuple[str, str], _Repo] = {}
        self.lfs: dict[str, bytes] = {}
        self.drop_downloads: dict[str, int] = {}
        self.refuse_uploads = 0
        self.requests: list[tuple[str, str]] = []
        self._lock = threading.Lock()
        self._counter = 0
        self._server: ThreadingHTTPServer | None = None
        self._thread: threading.Thread | None = None
        self._connections: set[Any] = set()
        """Open client connections: closed on stop, so none outlives its server."""
        self.connection_log: list[str] = []
        """The server's side of every connection (opened, each request and its status,
        closed and by whom), for a test's report: a rare "Server disconnected without
        sending a response" in the client is still unexplained."""

    # -- lifecycle --------------------------------------------------------------------------

    @property
    def endpoint(self) -> str:
        assert self._server is not None, "start() the FakeHub first"
        host, port = self._server.server_address[:2]
        return f"http://{host!s}:{port}"

    @property
    def blob_host(self) -> str:
        """Where LFS downloads are redirected: the same server under another host name, as
        the Hub redirects to a CDN host (the client then drops the Authorization header)."""
        assert self._server is not None, "start() the FakeHub first"
        return f"http://localhost:{self._server.server_address[1]}"

    def start(self) -> FakeHub:
        hub = self

        class Handler(_Handler):
            fake = hub

        self._server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self._server.daemon_threads = True
        self._thread = threading.Thread(target=self._server.serve_forever, daemon=True)
        self._thread.start()
        return self

    def stop(self) -> None:
        """Stop serving, and end every kept-alive connection: left open, a daemon handler
        thread would go on serving the client's pooled connection, and a later FakeHub on
        the same port would find requests answered by this one, or cut off mid-request.
        huggingface_hub's pooled client is closed too, so the next test starts afresh."""
        from huggingface_hub import close_session

        if self._server is not None:
            self._server.shutdown()
            self._server.server_close()
            self._server = None
        with self._lock:
            connections, self._connections = list(self._connections), set()
        for conn in connections:
            with contextlib.suppress(OSError):
                conn.shutdown(socket.SHUT_RDWR)
        close_session()

    # -- state helpers used by the handler and by tests ---------------------------------------

    def repo(self, repo_type: str, repo_id: str) -> _Repo | None:
        return self.repos.get((repo_type, repo_id))

    def files_at(self, repo_type: str, repo_id: str, revision: str = "main") -> dict[str, bytes]:
        """Every file of a repo at a revision, LFS content resolved (for test assertions)."""
        repo = self.repos[(repo_type, repo_id)]
        commit = repo.resolve(revision)
        assert commit is not None, f"no revision {revision}"
        return {
            p: f.content if f.content is not None else self.lfs[f.lfs_oid or ""]
            for p, f in commit.files.items()
        }

    def _new_sha(self, payload: str) -> str:
        self._counter += 1
        return hashlib.sha1(f"{self._counter}:{time.time_ns()}:{payload}".encode()).hexdigest()

    def _commit(
        self, repo: _Repo, branch: str, files: dict[str, _File], parent: str | None, message: str
    ) -> _Commit:
        commit = _Commit(self._new_sha(message), files, parent, message)
        repo.commits[commit.sha] = commit
        repo.branches[branch] = commit.sha
        return commit


class _Handler(BaseHTTPRequestHandler):
    fake: FakeHub
    protocol_version = "HTTP/1.1"

    def log_message(self, format: str, *args: Any) -> None:  # keep test output clean
        pass

    def setup(self) -> None:
        super().setup()
        with self.fake._lock:
            self.fake._connections.add(self.connection)
        self._note("opened")

    def finish(self) -> None:
        with self.fake._lock:
            self.fake._connections.discard(self.connection)
        self._note("closed")
        super().finish()

    def handle_one_request(self) -> None:
        super().handle_one_request()
        line = getattr(self, "raw_requestline", b"")  # typeshed does not declare it
        if not line:
            self._note("the client closed it")
        elif self.close_connection:
            # The server's own decision: the drop path, or http.server giving up on a
            # request line (an empty one, say, which it closes on without an answer).
            self._note(f"closing it after the request line {line[:80]!r}")

    def send_response(self, code: int, message: str | None = None) -> None:
        self._note(f"{self.command} {self.path[:120]} -> {code}")
        super().send_response(code, message)

    def _note(self, event: str) -> None:
        self.fake.connection_log.append(
            f"{time.monotonic():.3f} port {self.client_address[1]} "
            f"{threading.current_thread().name}: {event}"
        )

    # -- plumbing ---------------------------------------------------------------------------

    def _body(self) -> bytes:
        length = int(self.headers.get("Content-Length") or 0)
        return self.rfile.read(length) if length else b""

    def _send(
        self,
        status: int,
        body: bytes | dict | list | None = None,
        headers: dict[str, str] | None = None,
        head: bool = False,
    ) -> None:
        data = (
            json.dumps(body).encode()
            if isinstance(body, dict | list)
            else (body if isinstance(body, bytes) else b"")
        )
        self.send_response(status)
        hdrs = {"Content-Type": "application/json" if isinstance(body, dict | list) else ""}
        hdrs.update(headers or {})
        for k, v in hdrs.items():
            if v:
                self.send_header(k, v)
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        if not head:
            self.wfile.write(data)

    def _error(self, err: _HTTPError, head: bool = False) -> None:
        headers = {"X-Error-Message": err.message}
        if err.code:
            headers["X-Error-Code"] = err.code
        self._send(err.status, {"error": err.message}, headers, head=head)

    def _user(self) -> str | None:
        auth = self.headers.get("Authorization") or ""
        if not auth:
            return None
        token = auth.removeprefix("Bearer ").strip()
        user = self.fake.tokens.get(token)
        if user is None:
            raise _HTTPError(401, "Invalid credentials in Authorization header")
        return user

    def _readable(self, repo_type: str, repo_id: str) -> _Repo:
        user = self._user()
        repo = self.fake.repo(repo_type, repo_id)
        owner = repo_id.split("/")[0]
        if repo is None or (repo.private and user != owner):
            # The real Hub answers a private repo like a missing one: 401 without a token.
            status = 404 if user else 401
            raise _HTTPError(status, "Repository not found", "RepoNotFound")
        return repo

    def _writable(self, repo_type: str, repo_id: str) -> _Repo:
        user = self._user()
        if user is None:
            raise _HTTPError(401, "You must be authenticated to write to a repo")
        repo = self._readable(repo_type, repo_id)
        if user != repo_id.split("/")[0]:
            raise _HTTPError(403, f"You don't have the rights to write to {repo_id}")
        return repo

    @staticmethod
    def _revision(repo: _Repo, revision: str) -> _Commit:
        commit = repo.resolve(revision)
        if commit is None:
            raise _HTTPError(404, f"Invalid rev id: {unquote(revision)}", "RevisionNotFound")
        return commit

    # -- dispatch ---------------------------------------------------------------------------

    def do_GET(self) -> None:
        self._dispatch("GET")

    def do_HEAD(self) -> None:
        self._dispatch("HEAD")

    def do_POST(self) -> None:
        self._dispatch("POST")

    def do_PUT(self) -> None:
        self._dispatch("PUT")

    def do_DELETE(self) -> None:
        self._dispatch("DELETE")

    _REPO = r"(?P<rtype>datasets|models|spaces)/(?P<repo>[^/]+/[^/]+?)"

    def _dispatch(self, method: str) -> None:
        url = urlsplit(self.path)
        path, query = url.path, parse_qs(url.query)
        self.fake.requests.append((method, path))
        body = self._body() if method in ("POST", "PUT") else b""
        head = method == "HEAD"
        routes: list[tuple[str, str, Any]] = [
            ("POST", r"/api/repos/create", self._create_repo),
            ("POST", r"/api/validate-yaml", self._validate_yaml),
            ("GET", r"/api/whoami-v2", self._whoami),
            ("GET", rf"/api/{self._REPO}/refs", self._refs),
            ("GET", rf"/api/{self._REPO}(?:/revision/(?P<rev>[^/]+))?", self._info),
            ("GET", rf"/api/{self._REPO}/tree/(?P<rev>[^/]+)(?:/(?P<sub>.*))?", self._tree),
            ("POST", rf"/api/{self._REPO}/paths-info/(?P<rev>[^/]+)", self._paths_info),
            ("POST", rf"/api/{self._REPO}/branch/(?P<name>[^/]+)", self._create_branch),
            ("POST", rf"/api/{self._REPO}/tag/(?P<rev>[^/]+)", self._create_tag),
            ("DELETE", rf"/api/{self._REPO}/tag/(?P<name>[^/]+)", self._delete_tag),
            ("POST", rf"/api/{self._REPO}/preupload/(?P<rev>[^/]+)", self._preupload),
            ("POST", rf"/api/{self._REPO}/commit/(?P<rev>[^/]+)", self._commit),
            ("POST", rf"/{_GIT_REPO}\.git/info/lfs/objects/batch", self._lfs_batch),
            ("PUT", r"/lfs-upload/(?P<oid>[0-9a-f]{64})", self._lfs_put),
            ("POST", r"/lfs-verify", self._lfs_verify),
            ("GET", r"/lfs-blobs/(?P<oid>[0-9a-f]{64})", self._lfs_get),
            ("GET", rf"/{_GIT_REPO}/resolve/(?P<rev>[^/]+)/(?P<file>.+)", self._resolve),
        ]  # fmt: skip
        for verb, pattern, fn in routes:
            if verb != method and not (verb == "GET" and head):
                continue
            m = re.fullmatch(pattern, path)
            if m is None:
                continue
            params = {k: v for k, v in m.groupdict().items()}
            if "rtype" in params:
                raw = (params.pop("rtype") or "models").strip("/")
                params["repo_type"] = _PLURAL[raw if raw.endswith("s") else raw + "s"]
            try:
                with self.fake._lock:
                    result = fn(body=body, query=query, head=head, **params)
                if result is not None:  # handlers that stream send their own response
                    status, payload, headers = result
                    self._send(status, payload, headers, head=head)
            except _HTTPError as err:
                self._error(err, head=head)
            return
        self._error(_HTTPError(404, f"FakeHub has no route {method} {path}"), head=head)

    # -- repos ------------------------------------------------------------------------------

    def _create_repo(self, body: bytes, **_: Any) -> tuple[int, Any, None]:
        user = self._user()
        if user is None:
            raise _HTTPError(401, "You must be authenticated to create a repo")
        payload = json.loads(body)
        namespace = payload.get("organization") or user
        if namespace != user:
            raise _HTTPError(403, f"You don't have the rights to create a repo under {namespace}")
        repo_type = payload.get("type") or "model"
        repo_id = f"{namespace}/{payload['name']}"
        prefix = "" if repo_type == "model" else f"{repo_type}s/"
        url = f"{self.fake.endpoint}/{prefix}{repo_id}"
        if (repo_type, repo_id) in self.fake.repos:
            return 409, {"error": f"You already created this {repo_type} repo", "url": url}, None
        repo = _Repo(repo_type, repo_id, private=payload.get("visibility") == "private")
        # As on the Hub, a new repo starts with one commit holding .gitattributes.
        attrs = "".join(f"*{s} filter=lfs diff=lfs merge=lfs -text\n" for s in _LFS_SUFFIXES)
        self.fake._commit(repo, "main", {".gitattributes": _File(attrs.encode())}, None, "initial")
        self.fake.repos[(repo_type, repo_id)] = repo
        return 200, {"url": url, "name": repo_id}, None

    def _whoami(self, **_: Any) -> tuple[int, Any, None]:
        user = self._user()
        if user is None:
            raise _HTTPError(401, "Invalid user token.")
        return 200, {"type": "user", "name": user, "auth": {"type": "access_token"}}, None

    def _info(
        self, repo_type: str, repo: str, rev: str | None = None, **_: Any
    ) -> tuple[int, Any, None]:
        r = self._readable(repo_type, repo)
        commit = self._revision(r, rev or "main")
        info = {
            "id": repo,
            "author": repo.split("/")[0],
            "sha": commit.sha,
            "private": r.private,
            "disabled": False,
            "gated": False,
            "downloads": 0,
            "likes": 0,
            "tags": [],
            "lastModified": "2026-01-01T00:00:00.000Z",
            "createdAt": "2026-01-01T00:00:00.000Z",
            "siblings": [{"rfilename": p} for p in sorted(commit.files)],
        }
        return 200, info, None

    def _refs(self, repo_type: str, repo: str, **_: Any) -> tuple[int, Any, None]:
        r = self._readable(repo_type, repo)

        def refs(kind: str, table: dict[str, str]) -> list[dict[str, str]]:
            return [
                {"name": n, "ref": f"refs/{kind}/{n}", "targetCommit": s} for n, s in table.items()
            ]

        body = {"branches": refs("heads", r.branches), "tags": refs("tags", r.tags), "converts": []}
        return 200, body, None

    def _tree(
        self, repo_type: str, repo: str, rev: str, sub: str | None = None, query=None, **_: Any
    ) -> tuple[int, Any, None]:
        r = self._readable(repo_type, repo)
        commit = self._revision(r, rev)
        prefix = (unquote(sub).strip("/") + "/") if sub else ""
        recursive = (query or {}).get("recursive", ["false"])[0].lower() == "true"
        entries: dict[str, dict[str, Any]] = {}
        for p, f in sorted(commit.files.items()):
            if not p.startswith(prefix):
                continue
            rest = p[len(prefix) :]
            parts = rest.split("/")
            for i in range(1, len(parts)):  # the folders on the way
                d = prefix + "/".join(parts[:i])
                if recursive or i == 1:
                    entries.setdefault(
                        d, {"type": "directory", "oid": "0" * 40, "size": 0, "path": d}
                    )
            if recursive or len(parts) == 1:
                entries[p] = self._entry(p, f)
        return 200, list(entries.values()), None

    @staticmethod
    def _entry(path: str, f: _File) -> dict[str, Any]:
        entry: dict[str, Any] = {"type": "file", "oid": f.blob_id, "size": f.size, "path": path}
        if f.lfs_oid is not None:
            entry["lfs"] = {"oid": f.lfs_oid, "size": f.lfs_size, "pointerSize": len(f.pointer)}
        return entry

    def _paths_info(self, repo_type: str, repo: str, rev: str, body: bytes, **_: Any):
        r = self._readable(repo_type, repo)
        commit = self._revision(r, rev)
        paths = parse_qs(body.decode()).get("paths", []) if body else []
        if body.startswith(b"{"):
            paths = json.loads(body).get("paths", [])
        out = [self._entry(p, commit.files[p]) for p in paths if p in commit.files]
        return 200, out, None

    def _create_branch(self, repo_type: str, repo: str, name: str, body: bytes, **_: Any):
        r = self._writable(repo_type, repo)
        branch = unquote(name)
        if branch in r.branches:
            raise _HTTPError(409, f"Branch {branch} already exists")
        start = (json.loads(body) if body else {}).get("startingPoint") or "main"
        r.branches[branch] = self._revision(r, start).sha
        return 200, {}, None

    def _create_tag(self, repo_type: str, repo: str, rev: str, body: bytes, **_: Any):
        r = self._writable(repo_type, repo)
        tag = json.loads(body)["tag"]
        if tag in r.tags:
            raise _HTTPError(409, f"Tag {tag} already exists")
        r.tags[tag] = self._revision(r, rev).sha
        return 200, {}, None

    def _delete_tag(self, repo_type: str, repo: str, name: str, **_: Any):
        r = self._writable(repo_type, repo)
        if r.tags.pop(unquote(name), None) is None:
            raise _HTTPError(404, f"Invalid rev id: {unquote(name)}", "RevisionNotFound")
        return 200, {}, None

    # -- upload -----------------------------------------------------------------------------

    def _preupload(self, repo_type: str, repo: str, rev: str, body: bytes, **_: Any):
        r = self._writable(repo_type, repo)
        commit = r.resolve(rev)
        files = []
        for f in json.loads(body)["files"]:
            sample = base64.b64decode(f["sample"])
            lfs = f["path"].endswith(_LFS_SUFFIXES) or f["size"] >= 10 * 2**20 or b"\0" in sample
            existing = commit.files.get(f["path"]) if commit else None
            files.append(
                {
                    "path": f["path"],
                    "uploadMode": "lfs" if lfs else "regular",
                    "shouldIgnore": False,
                    "oid": existing.blob_id if existing else None,
                }
            )
        return 200, {"files": files, "commitOid": commit.sha if commit else None}, None

    def _lfs_batch(self, repo_type: str, repo: str, body: bytes, **_: Any):
        self._writable(repo_type, repo)
        payload = json.loads(body)
        if "basic" not in payload.get("transfers", ["basic"]):
            raise _HTTPError(422, "FakeHub only offers the basic LFS transfer")
        objects = []
        for obj in payload["objects"]:
            entry: dict[str, Any] = {"oid": obj["oid"], "size": obj["size"], "authenticated": True}
            if obj["oid"] not in self.fake.lfs:  # known blobs need no upload, as on the Hub
                entry["actions"] = {
                    "upload": {"href": f"{self.fake.endpoint}/lfs-upload/{obj['oid']}"},
                    "verify": {"href": f"{self.fake.endpoint}/lfs-verify"},
                }
            objects.append(entry)
        return 200, {"transfer": "basic", "objects": objects}, None

    def _lfs_put(self, oid: str, body: bytes, **_: Any):
        if hashlib.sha256(body).hexdigest() != oid:
            raise _HTTPError(400, "the uploaded content does not match its sha256")
        self.fake.lfs[oid] = body
        return 200, b"", None

    def _lfs_verify(self, body: bytes, **_: Any):
        obj = json.loads(body)
        blob = self.fake.lfs.get(obj["oid"])
        if blob is None or len(blob) != obj["size"]:
            raise _HTTPError(404, f"LFS object {obj['oid']} was not uploaded")
        return 200, {}, None

    def _commit(self, repo_type: str, repo: str, rev: str, body: bytes, **_: Any):
        r = self._writable(repo_type, repo)
        branch = unquote(rev)
        if branch not in r.branches:
            raise _HTTPError(404, f"Invalid rev id: {branch}", "RevisionNotFound")
        parent = r.commits[r.branches[branch]]
        files = dict(parent.files)
        message = ""
        uploads = False  # whether the commit adds or changes a file
        for line in body.splitlines():
            if not line.strip():
                continue
            op = json.loads(line)
            key, value = op["key"], op["value"]
            if key == "header":
                message = value.get("summary", "")
                want = value.get("parentCommit")
                if want and not parent.sha.startswith(want):
                    raise _HTTPError(412, "A commit has happened since the parent commit")
            elif key == "file":
                uploads = True
                files[value["path"]] = _File(content=base64.b64decode(value["content"]))
            elif key == "lfsFile":
                uploads = True
                blob = self.fake.lfs.get(value["oid"])
                if blob is None or len(blob) != value["size"]:
                    raise _HTTPError(422, f"LFS object of {value['path']} was never uploaded")
                files[value["path"]] = _File(lfs_oid=value["oid"], lfs_size=value["size"])
            elif key == "deletedFile":
                files.pop(value["path"], None)
            elif key == "deletedFolder":
                folder = value["path"].rstrip("/") + "/"
                files = {p: f for p, f in files.items() if not p.startswith(folder)}
            else:
                raise _HTTPError(400, f"FakeHub does not support commit operation {key!r}")
        if uploads and self.fake.refuse_uploads != 0:
            self.fake.refuse_uploads -= self.fake.refuse_uploads > 0
            raise _HTTPError(500, "FakeHub: the upload failed (injected fault)")
        commit = self.fake._commit(r, branch, files, parent.sha, message)
        prefix = "" if repo_type == "model" else f"{repo_type}s/"
        body_out = {
            "commitUrl": f"{self.fake.endpoint}/{prefix}{repo}/commit/{commit.sha}",
            "commitOid": commit.sha,
            "success": True,
        }
        return 200, body_out, None

    def _validate_yaml(self, body: bytes, **_: Any):
        content = json.loads(body)["content"]
        m = re.match(r"^---\n(.*?)\n---", content, re.S)
        if m is None:
            raise _HTTPError(400, "the card has no YAML metadata block")
        try:
            yaml.safe_load(m.group(1))
        except yaml.YAMLError as err:
            raise _HTTPError(400, f"invalid YAML metadata: {err}") from None
        return 200, {"errors": [], "warnings": []}, None

    # -- download ---------------------------------------------------------------------------

    def _resolve(self, repo_type: str, repo: str, rev: str, file: str, head: bool, **_: Any):
        r = self._readable(repo_type, repo)
        commit = self._revision(r, rev)
        path = unquote(file)
        f = commit.files.get(path)
        if f is None:
            err = _HTTPError(404, f"Entry not found: {path}", "EntryNotFound")
            self._send(
                404,
                {"error": err.message},
                {"X-Error-Code": "EntryNotFound", "X-Error-Message": err.message,
                 "X-Repo-Commit": commit.sha},
                head=head,
            )  # fmt: skip
            return None
        headers = {"X-Repo-Commit": commit.sha}
        if f.content is not None:
            headers["ETag"] = f'"{f.blob_id}"'
            return self._serve(f.content, headers, head, drop_key=path)
        # LFS: a redirect to the blob store, the linked etag and size in headers, as the Hub does.
        headers.update(
            {
                "Location": f"{self.fake.blob_host}/lfs-blobs/{f.lfs_oid}?path={path}",
                "X-Linked-Etag": f'"{f.lfs_oid}"',
                "X-Linked-Size": str(f.lfs_size),
                "ETag": f'"{f.blob_id}"',
            }
        )
        return 302, b"", headers

    def _lfs_get(self, oid: str, head: bool, query=None, **_: Any):
        blob = self.fake.lfs.get(oid)
        if blob is None:
            raise _HTTPError(404, "no such blob")
        path = (query or {}).get("path", [""])[0]
        return self._serve(blob, {"ETag": f'"{oid}"'}, head, drop_key=path)

    def _serve(self, data: bytes, headers: dict[str, str], head: bool, drop_key: str):
        start, total = 0, len(data)
        rng = self.headers.get("Range")
        status = 200
        if rng:
            m = re.fullmatch(r"bytes=(\d+)-(\d*)", rng.strip())
            if m:
                start = int(m.group(1))
                end = int(m.group(2)) + 1 if m.group(2) else len(data)
                headers["Content-Range"] = f"bytes {start}-{end - 1}/{len(data)}"
                data = data[start:end]
                status = 206
        headers["Accept-Ranges"] = "bytes"
        remaining = self.fake.drop_downloads.get(drop_key, 0)
        if head or remaining == 0:
            return status, data, headers
        if remaining > 0:
            self.fake.drop_downloads[drop_key] = remaining - 1
        # Cut the connection half-way: full headers, half the body, then a closed socket.
        # Counting from the start of the file, so a resumed request makes no progress.
        self.send_response(status)
        for k, v in headers.items():
            self.send_header(k, v)
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data[: max(0, total // 2 - start)])
        self.wfile.flush()
        self.close_connection = True
        with contextlib.suppress(OSError):
            self.connection.shutdown(socket.SHUT_RDWR)
        return None


def point_client_at(hub: FakeHub | str, monkeypatch: Any, token: str | None, home: Any) -> None:
    """Point the real huggingface_hub client, in this process and in subprocesses, at
    ``hub``: HF_ENDPOINT in the environment, and what huggingface_hub computed from it at
    import (ENDPOINT, the resolve URL template, the module-level HfApi); Xet off (see the
    module docstring); ``token`` as HF_TOKEN (None: no token at all, not even a stored
    one); LeRobot's home in ``home``; progress bars off."""
    from pathlib import Path

    from huggingface_hub import constants, hf_api

    endpoint = hub if isinstance(hub, str) else hub.endpoint
    monkeypatch.setenv("HF_ENDPOINT", endpoint)
    monkeypatch.setattr(constants, "ENDPOINT", endpoint)
    # huggingface_hub's module-level functions (upload_file, ...) are methods of one HfApi
    # made at import, which copied the endpoint then.
    monkeypatch.setattr(hf_api.api, "endpoint", endpoint)
    monkeypatch.setattr(
        constants,
        "HUGGINGFACE_CO_URL_TEMPLATE",
        endpoint + "/{repo_id}/resolve/{revision}/{filename}",
    )
    monkeypatch.setenv("HF_HUB_DISABLE_XET", "1")
    monkeypatch.setattr(constants, "HF_HUB_DISABLE_XET", True)
    monkeypatch.setenv("HF_HUB_DISABLE_PROGRESS_BARS", "1")
    monkeypatch.delenv("HUGGING_FACE_HUB_TOKEN", raising=False)
    if token is None:
        monkeypatch.delenv("HF_TOKEN", raising=False)
    else:
        monkeypatch.setenv("HF_TOKEN", token)
    no_file = str(Path(home) / "no-stored-token")
    monkeypatch.setenv("HF_TOKEN_PATH", no_file)
    monkeypatch.setattr(constants, "HF_TOKEN_PATH", no_file)
    monkeypatch.setenv("HF_LEROBOT_HOME", str(home))
    monkeypatch.delenv("HF_HUB_OFFLINE", raising=False)
    monkeypatch.setattr(constants, "HF_HUB_OFFLINE", False)
