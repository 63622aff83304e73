"""A loopback stand-in for the Hugging Face Hub's HTTP API (model repos), for the real client.

Implements what ``create_repo``, ``upload_file``, ``hf_hub_download`` and ``model_info`` need:
repo creation, preupload, NDJSON commits with base64 files, YAML validation, ``resolve`` (HEAD
and GET) and model info. Files are kept in memory per commit. ``cut_next_download`` makes the
next GET of a file stop halfway, like a dropped connection.
"""

from __future__ import annotations

import base64
import hashlib
import json
import threading
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any
from urllib.parse import unquote, urlparse


@dataclass
class Repo:
    commits: list[tuple[str, dict[str, bytes]]] = field(default_factory=list)

    def files_at(self, revision: str) -> tuple[str, dict[str, bytes]] | None:
        if not self.commits:
            return None
        if revision in ("main", "HEAD"):
            return self.commits[-1]
        for sha, files in self.commits:
            if sha == revision:
                return sha, files
        return None


class FakeHub:
    def __init__(self) -> None:
        self.repos: dict[str, Repo] = {}
        self.cut_next_download = False
        self.downloads = 0
        self._server = ThreadingHTTPServer(("127.0.0.1", 0), self._handler())
        self._thread = threading.Thread(target=self._server.serve_forever, daemon=True)

    @property
    def endpoint(self) -> str:
        host, port = self._server.server_address[:2]
        return f"http://{host}:{port}"

    def start(self) -> FakeHub:
        self._thread.start()
        return self

    def stop(self) -> None:
        self._server.shutdown()
        self._server.server_close()

    def tamper(self, repo_id: str, path: str) -> None:
        """Flip one byte of ``path`` in the newest commit, in place (same commit sha)."""
        _, files = self.repos[repo_id].commits[-1]
        data = bytearray(files[path])
        data[len(data) // 2] ^= 0x01
        files[path] = bytes(data)

    def _handler(self) -> type[BaseHTTPRequestHandler]:
        hub = self

        class Handler(BaseHTTPRequestHandler):
            protocol_version = "HTTP/1.1"

            def log_message(self, *args: Any) -> None:  # quiet
                pass

            def _json(self, status: int, payload: Any, headers: dict[str, str] | None = None) -> None:
                body = json.dumps(payload).encode()
                self.send_response(status)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(body)))
                for k, v in (headers or {}).items():
                    self.send_header(k, v)
                self.end_headers()
                self.wfile.write(body)

            def _body(self) -> bytes:
                return self.rfile.read(int(self.headers.get("Content-Length", 0)))

            def do_POST(self) -> None:
                path = urlparse(self.path).path
                body = self._body()
                if path == "/api/repos/create":
                    req = json.loads(body)
                    repo_id = f"{req['organization']}/{req['name']}" if req.get("organization") else req["name"]
                    if repo_id in hub.repos:
                        self._json(
                            409, {"error": "You already created this model repo", "url": f"{hub.endpoint}/{repo_id}"}
                        )
                        return
                    hub.repos[repo_id] = Repo()
                    self._json(200, {"url": f"{hub.endpoint}/{repo_id}"})
                elif path == "/api/validate-yaml":
                    self._json(200, {"errors": [], "warnings": []})
                elif "/preupload/" in path:
                    files = json.loads(body)["files"]
                    self._json(
                        200,
                        {"files": [{"path": f["path"], "uploadMode": "regular", "shouldIgnore": False} for f in files]},
                    )
                elif "/commit/" in path:
                    repo_id = path.split("/api/models/")[1].split("/commit/")[0]
                    repo = hub.repos.get(unquote(repo_id))
                    if repo is None:
                        self._json(404, {"error": "Repository not found"}, {"X-Error-Code": "RepoNotFound"})
                        return
                    files = dict(repo.commits[-1][1]) if repo.commits else {}
                    for line in body.decode().splitlines():
                        item = json.loads(line)
                        if item["key"] == "file":
                            files[item["value"]["path"]] = base64.b64decode(item["value"]["content"])
                        elif item["key"] == "deletedFile":
                            files.pop(item["value"]["path"], None)
                    sha = hashlib.sha1(
                        json.dumps(sorted((k, hashlib.sha256(v).hexdigest()) for k, v in files.items())).encode()
                        + str(len(repo.commits)).encode()
                    ).hexdigest()
                    repo.commits.append((sha, files))
                    self._json(200, {"commitUrl": f"{hub.endpoint}/{repo_id}/commit/{sha}", "commitOid": sha})
                else:
                    self._json(404, {"error": f"unknown endpoint {path}"})

            def _resolve(self, head: bool) -> None:
                path = unquote(urlparse(self.path).path)
                before, _, rest = path.partition("/resolve/")
                repo_id = before.lstrip("/")
                revision, _, filename = rest.partition("/")
                repo = hub.repos.get(repo_id)
                if repo is None:
                    self._json(404, {"error": "Repository not found"}, {"X-Error-Code": "RepoNotFound"})
                    return
                found = repo.files_at(revision)
                if found is None:
                    self._json(404, {"error": "Revision not found"}, {"X-Error-Code": "RevisionNotFound"})
                    return
                sha, files = found
                if filename not in files:
                    self._json(404, {"error": "Entry not found"}, {"X-Error-Code": "EntryNotFound"})
                    return
                data = files[filename]
                self.send_response(200)
                self.send_header("X-Repo-Commit", sha)
                self.send_header("ETag", f'"{hashlib.sha256(data).hexdigest()}"')
                self.send_header("Content-Length", str(len(data)))
                self.send_header("Content-Type", "application/octet-stream")
                self.end_headers()
                if head:
                    return
                hub.downloads += 1
                if hub.cut_next_download:
                    hub.cut_next_download = False
                    self.wfile.write(data[: len(data) // 2])
                    self.wfile.flush()
                    self.close_connection = True
                    self.connection.shutdown(2)
                    return
                self.wfile.write(data)

            def do_HEAD(self) -> None:
                self._resolve(head=True)

            def do_GET(self) -> None:
                path = urlparse(self.path).path
                if path.startswith("/api/models/"):
                    rest = path[len("/api/models/") :]
                    repo_id, _, revision = rest.partition("/revision/")
                    repo = hub.repos.get(unquote(repo_id))
                    found = repo.files_at(unquote(revision) or "main") if repo else None
                    if found is None:
                        self._json(404, {"error": "Repository not found"}, {"X-Error-Code": "RepoNotFound"})
                        return
                    sha, files = found
                    self._json(200, {"id": repo_id, "sha": sha, "siblings": [{"rfilename": f} for f in files]})
                elif path.startswith("/api/"):
                    self._json(200, {})
                else:
                    self._resolve(head=False)

        return Handler
