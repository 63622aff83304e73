"""The checkpoint registry: ``checkpoints.yaml`` entries, and names resolved to verified files.

``resolve(name)`` tries, in order: an existing path; the entry's bundled file under ``zoo/``;
the local Hugging Face cache at the pinned revision; ``hf_hub_download`` at that revision (not
when ``HF_HUB_OFFLINE`` is set); then raises a :class:`RegistryError` that says what to do. The
sha256 recorded in the entry is checked after every fetch; a mismatching file is refused and
removed from the cache, so nothing corrupt stays behind.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

import yaml

from habi_zoo.common.checkpoint import read_header
from habi_zoo.common.files import atomic_write_text
from habi_zoo.common.naming import did_you_mean
from habi_zoo.data.tasks import TASKS
from habi_zoo.resources import checkpoints_file, resource_path

REGISTRY_FORMAT_VERSION = 1
STATUSES = ("bundled", "hub", "not_trained")


class RegistryError(LookupError):
    """A name that does not resolve to a usable checkpoint; the message says why and what to do."""

    def __str__(self) -> str:
        return str(self.args[0])


@dataclass
class Entry:
    """One registry entry, named ``<algo>-<task>``."""

    algo: str
    task: str
    status: str
    dataset_id: str | None = None
    teacher: str | None = None
    file: str | None = None
    sha256: str | None = None
    repo_id: str | None = None
    revision: str | None = None
    bundled_path: str | None = None
    reason: str | None = None
    """Why there is no file yet (status not_trained)."""
    budget: dict[str, Any] | None = None
    results: dict[str, Any] | None = None
    extra: dict[str, Any] = field(default_factory=dict)

    def train_command(self, name: str) -> str:
        teacher = f", teacher={self.teacher!r}" if self.teacher else ""
        cls = self.algo.upper()
        return (
            f"python -c \"from habi_zoo import {cls}; kw, n = {cls}.zoo_hyperparams('{self.task}'); "
            f"{cls}('MlpPolicy', '{self.task}'{teacher}, **kw).learn(n).save('{name}')\""
        )


def registry_path() -> Path:
    """``$HABI_ZOO_REGISTRY`` or the packaged ``checkpoints.yaml``."""
    env = os.environ.get("HABI_ZOO_REGISTRY")
    return Path(env) if env else checkpoints_file()


def load_registry(path: Path | None = None) -> dict[str, Entry]:
    """All entries, validated: unknown keys, algorithms, tasks or statuses are errors."""
    path = path or registry_path()
    data = yaml.safe_load(path.read_text()) or {}
    if data.get("format_version") != REGISTRY_FORMAT_VERSION:
        raise RegistryError(
            f"{path}: format_version must be {REGISTRY_FORMAT_VERSION}, got {data.get('format_version')!r}"
        )
    unknown_top = set(data) - {"format_version", "checkpoints"}
    if unknown_top:
        raise RegistryError(f"{path}: unknown top-level keys {sorted(unknown_top)}")
    allowed = [f.name for f in fields(Entry)]
    entries: dict[str, Entry] = {}
    for name, raw in (data.get("checkpoints") or {}).items():
        if not isinstance(raw, dict):
            raise RegistryError(f"{path}: entry {name!r} must be a mapping")
        for key in raw:
            if key not in allowed:
                raise RegistryError(f"{path}: entry {name!r} has unknown key {key!r}.{did_you_mean(key, allowed)}")
        entry = Entry(**raw)
        if not name.startswith(f"{entry.algo}-") or entry.task not in TASKS:
            raise RegistryError(
                f"{path}: entry {name!r} has algo {entry.algo!r} / task {entry.task!r}; "
                "its name must start with its algo (as in hi-maze2d-umaze) and its task must be a known task"
            )
        if entry.status not in STATUSES:
            raise RegistryError(f"{path}: entry {name!r} has status {entry.status!r}; expected one of {STATUSES}")
        if entry.status != "not_trained" and not (entry.file and entry.sha256):
            raise RegistryError(f"{path}: entry {name!r} is {entry.status} but has no file and sha256")
        entries[name] = entry
    return entries


def save_registry(entries: dict[str, Entry], path: Path | None = None) -> None:
    """Write the registry atomically (temp file, then rename)."""
    path = path or registry_path()
    body = {
        "format_version": REGISTRY_FORMAT_VERSION,
        "checkpoints": {name: _compact(asdict(entry)) for name, entry in entries.items()},
    }
    header = (
        "# habi-zoo checkpoint registry (DESIGN section 5); `habi-zoo list` shows it, `habi-zoo upload` updates it.\n"
    )
    tmp = path.with_suffix(".yaml.tmp")
    tmp.write_text(header + yaml.safe_dump(body, sort_keys=False, width=120))
    os.replace(tmp, path)


def _compact(entry: dict[str, Any]) -> dict[str, Any]:
    return {k: v for k, v in entry.items() if v not in (None, {}, [])}


def sha256_file(path: Path) -> str:
    digest = hashlib.sha256()
    with path.open("rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def hub_cache_dir() -> Path:
    """``$HF_HUB_CACHE``, else ``$HF_HOME/hub``, else ``~/.cache/huggingface/hub`` (read at call time)."""
    if os.environ.get("HF_HUB_CACHE"):
        return Path(os.environ["HF_HUB_CACHE"])
    return Path(os.environ.get("HF_HOME", Path.home() / ".cache" / "huggingface")) / "hub"


def hub_offline() -> bool:
    return os.environ.get("HF_HUB_OFFLINE", "").strip().lower() in ("1", "true", "yes", "on")


def _verified(path: Path, expected: str | None, source: str) -> Path:
    if expected is not None and sha256_file(path) != expected:
        raise RegistryError(f"{source}: sha256 mismatch for {path.name} (file corrupt or tampered); refusing it")
    return path


def _drop_cached(path: Path) -> None:
    """Remove a cached snapshot file and the blob it points to."""
    blob = path.resolve()
    path.unlink(missing_ok=True)
    if blob != path:
        blob.unlink(missing_ok=True)


def _from_hub(repo_id: str, filename: str, revision: str | None, expected: str | None) -> Path:
    # imported at call time: huggingface_hub reads HF_ENDPOINT and HF_HUB_OFFLINE once, when first
    # imported, and a user may set them after importing habi_zoo
    from huggingface_hub import hf_hub_download, try_to_load_from_cache

    cache = hub_cache_dir()
    cached = try_to_load_from_cache(repo_id, filename, cache_dir=cache, revision=revision)
    if isinstance(cached, str):
        try:
            return _verified(Path(cached), expected, f"cached {repo_id}@{revision}")
        except RegistryError:
            _drop_cached(Path(cached))  # fall through to a fresh download
    if hub_offline():
        raise RegistryError(
            f"{repo_id}/{filename}@{revision} is not in the local Hugging Face cache ({cache}) and "
            "HF_HUB_OFFLINE is set; download it online first with `habi-zoo download NAME`"
        )
    try:
        path = Path(
            hf_hub_download(
                repo_id,
                filename,
                revision=revision,
                cache_dir=cache,
                endpoint=os.environ.get("HF_ENDPOINT"),
                library_name="habi-zoo",
            )
        )
    except Exception as exc:
        raise RegistryError(
            f"could not download {filename} from {repo_id}@{revision}: {type(exc).__name__}: {exc}"
        ) from exc
    try:
        return _verified(path, expected, f"downloaded {repo_id}@{revision}")
    except RegistryError:
        _drop_cached(path)
        raise


def resolve(name_or_path: str | os.PathLike[str], algo: str | None = None) -> Path:
    """The verified checkpoint file for a path, a registry name or a hub repo id (``org/name``)."""
    path = Path(name_or_path)
    if path.exists():
        return path
    if path.suffix != ".zip" and path.with_suffix(".zip").exists():
        return path.with_suffix(".zip")
    name = str(name_or_path)
    entries = load_registry()
    if name in entries:
        entry = entries[name]
        if algo is not None and entry.algo != algo:
            raise RegistryError(
                f"{name!r} is a {entry.algo.upper()} checkpoint; load it with {entry.algo.upper()}.load"
            )
        if entry.status == "not_trained":
            raise RegistryError(
                f"{name!r} has no checkpoint yet: {entry.reason}.\nTrain it with:\n  {entry.train_command(name)}"
            )
        if entry.bundled_path:
            bundled = _bundled(entry.bundled_path)
            if bundled is not None:
                return _verified(bundled, entry.sha256, f"bundled {name}")
        if entry.repo_id and entry.file:
            return _from_hub(entry.repo_id, entry.file, entry.revision, entry.sha256)
        if entry.bundled_path:
            raise RegistryError(
                f"{name!r} is bundled as {entry.bundled_path} in the source repository, which is not here (an "
                "installed wheel does not carry zoo/) and has no Hub repo: load it from a checkout of "
                "habi-zoo, or publish it with `habi-zoo upload`"
            )
        raise RegistryError(f"{name!r} is registered but its file {entry.file!r} is neither bundled nor on the hub")
    if name.count("/") == 1 and not name.endswith(".zip"):  # a hub repo id: <org>/<name>.zip at main
        return _from_hub(name, f"{name.split('/')[1]}.zip", None, None)
    hint = did_you_mean(name, entries)
    raise RegistryError(
        f"{name!r} is not a file, a registry name or a hub repo id.{hint} `habi-zoo list` shows the registry."
    )


def zoo_folder(registry: Path | None = None) -> Path:
    """Where :func:`bundle` writes a registry's files: ``zoo/`` beside its ``checkpoints.yaml``."""
    return (registry or registry_path()).parent / "zoo"


def eval_record_path(name: str, variant: str = "") -> Path:
    """``zoo/evals/<name><variant>.json``: the evaluation behind a bundled file's results
    (``variant`` e.g. ``-n1``)."""
    return zoo_folder() / "evals" / f"{name}{variant}.json"


def write_eval_record(name: str, row: dict[str, Any], variant: str = "") -> Path:
    """Record an evaluation row (with its per-episode returns and action digests) as the bundled
    ``name``'s, in :func:`eval_record_path`."""
    path = eval_record_path(name, variant)
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(path, json.dumps([row | {"name": name}], indent=2))
    return path


def read_eval_record(name: str, variant: str = "") -> dict[str, Any] | None:
    """The row :func:`write_eval_record` wrote, or None."""
    path = eval_record_path(name, variant)
    if not path.is_file():
        return None
    [row] = json.loads(path.read_text())
    return dict(row)


def _bundled(relative: str) -> Path | None:
    """A bundled file, beside the registry in use, else in the package's own ``zoo/`` (for a copy
    of the packaged registry elsewhere)."""
    roots = [registry_path().parent]
    with contextlib.suppress(FileNotFoundError):
        roots.append(resource_path("zoo").parent)
    for root in roots:
        if (root / relative).is_file():
            return root / relative
    return None


def bundle(
    name: str,
    source: Path,
    results: dict[str, Any] | None = None,
    budget: dict[str, Any] | None = None,
    registry: Path | None = None,
    zoo_dir: Path | None = None,
) -> Entry:
    """Copy a trained checkpoint to ``zoo/<name>.zip`` beside the registry (or into ``zoo_dir``) and
    record it (sha256, budget, results).

    The checkpoint must hold the entry's algorithm and task; an HI records its teacher's name,
    which becomes the entry's teacher. The copy is atomic, and the registry is written last.
    """
    registry = registry or registry_path()
    entries = load_registry(registry)
    if name not in entries:
        raise RegistryError(f"{name!r} is not in {registry}.{did_you_mean(name, entries)}")
    entry = entries[name]
    header = read_header(source)
    if (header.algo, header.task) != (entry.algo, entry.task):
        raise RegistryError(
            f"{source} holds {header.algo} on {header.task or '?'}; the entry {name!r} is {entry.algo} on {entry.task}"
        )
    if not header.dataset.ref_scores:
        raise RegistryError(
            f"{source} records no reference scores of its dataset, so its scores could not be normalized "
            "where the dataset is absent; load it and save it again with the dataset on disk"
        )
    zoo_dir = zoo_dir or zoo_folder(registry)
    zoo_dir.mkdir(parents=True, exist_ok=True)
    target = zoo_dir / f"{name}.zip"
    tmp = target.with_suffix(".zip.tmp")
    tmp.write_bytes(Path(source).read_bytes())
    os.replace(tmp, target)
    entry.status, entry.file, entry.sha256 = "bundled", target.name, sha256_file(target)
    entry.bundled_path, entry.reason = f"zoo/{target.name}", None
    entry.dataset_id = header.dataset.id
    if header.teacher_name:
        entry.teacher = header.teacher_name
    entry.budget, entry.results = budget, results
    save_registry(entries, registry)
    return entry


def record_results(name: str, results: dict[str, Any], registry: Path | None = None) -> Entry:
    """Replace the ``results`` of a bundled entry (a re-evaluation of the same file); its ``note`` stays."""
    registry = registry or registry_path()
    entries = load_registry(registry)
    if name not in entries:
        raise RegistryError(f"{name!r} is not in {registry}.{did_you_mean(name, entries)}")
    entry = entries[name]
    if entry.status != "bundled":
        raise RegistryError(f"{name!r} is {entry.status}, not bundled: record results with `habi-zoo bundle NAME FILE`")
    note = (entry.results or {}).get("note")
    entry.results = results | ({"note": note} if note and "note" not in results else {})
    save_registry(entries, registry)
    return entry
