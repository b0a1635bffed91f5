"""What identifies a benchmark run: the configuration's canonical form and hash inputs, and the
code version that ran it (:mod:`comres.benchmark.config`, :mod:`comres.benchmark.store`)."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import yaml

__all__ = ["canonical_config", "code_version", "digest", "dir_fingerprint", "file_fingerprint"]


def canonical_config(dumped: dict[str, Any]) -> dict[str, Any]:
    """An experiment's ``model_dump(mode="json")`` as it is hashed: map, paper-directory and
    heat-map files by name and content, cassettes by file name, credentials redacted."""
    from comres.reasoning.redact import redact

    # credentials (a password in a base_url) do not change what was run
    data = redact(dumped)
    if data.get("soft_penalties", True) is True:  # absent before the field existed: same hash
        data.pop("soft_penalties", None)
    for task in data["tasks"]:
        if not task.get("prior_regions"):  # absent before the field existed: same hash
            task.pop("prior_regions", None)
        for e in task.get("prior_regions") or ():
            if isinstance(e.get("heatmap"), str):
                e["heatmap"] = file_fingerprint(Path(e["heatmap"]))
    for group in data["maps"]:
        if group.get("label") is None:  # absent before the field existed: same hash
            group.pop("label", None)
        if group.get("files"):
            group["files"] = [file_fingerprint(Path(f)) for f in group["files"]]
        if isinstance(group.get("paper_dir"), dict):
            pd = group["paper_dir"]
            pd["path"] = dir_fingerprint(Path(pd["path"]))
    for entry in data["planners"] if isinstance(data["planners"], list) else ():
        if isinstance(entry, dict):  # a cassette by its name: a moved folder still resumes
            for opts in [
                entry.get("options") or {},
                *(entry.get("task_options") or {}).values(),
            ]:
                if isinstance(opts.get("cassette"), str):
                    opts["cassette"] = Path(opts["cassette"]).name
    out: dict[str, Any] = data
    return out


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def digest(data: dict[str, Any]) -> str:
    """SHA-256 (first 16 hex) of ``data`` as sorted JSON."""
    blob = json.dumps(data, sort_keys=True).encode()
    return hashlib.sha256(blob).hexdigest()[:16]


def file_fingerprint(path: Path) -> Any:
    """Name and content hash of a map file; a map_server YAML also brings its image's hash.
    A file that cannot be read enters by its path (loading it will fail with a clear error)."""
    try:
        out: dict[str, Any] = {"name": path.name, "sha256": _sha256(path)}
        if path.suffix.lower() in (".yaml", ".yml"):
            meta = yaml.safe_load(path.read_text(encoding="utf-8"))
            image = meta.get("image") if isinstance(meta, dict) else None
            if isinstance(image, str) and (path.parent / image).is_file():
                out["image_sha256"] = _sha256(path.parent / image)
    except (OSError, UnicodeDecodeError, yaml.YAMLError):
        return str(path)
    return out


def dir_fingerprint(path: Path) -> Any:
    """Names and content hashes of the files directly in a paper directory (or its path when
    it cannot be listed)."""
    try:
        files = sorted(p for p in path.iterdir() if p.is_file())
        return [[p.name, _sha256(p)] for p in files]
    except OSError:
        return str(path)


def code_version() -> str:
    """``comres <version>`` plus the git commit (``+dirty`` with local changes) when the
    package runs from a git checkout."""
    import subprocess

    import comres

    version = f"comres {comres.__version__}"
    root = Path(comres.__file__).resolve().parent
    try:
        head = subprocess.run(
            ["git", "-C", str(root), "rev-parse", "--short", "HEAD"],
            capture_output=True,
            text=True,
            timeout=5,
            check=True,
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no", "."],
            capture_output=True,
            text=True,
            timeout=5,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return version
    return f"{version} git {head}{'+dirty' if dirty else ''}" if head else version
