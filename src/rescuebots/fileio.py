"""Writing output safely: never a partial file, never a file or folder the program did not write.

Two kinds of output, one rule: what exists at the output path is replaced only when this program
wrote it earlier.

* A **file** (a trace, a replay, a timeline, a schema) carries a signature,
  :data:`SIGNATURE` followed by the version, inside its own format (a JSON key, an HTML meta tag,
  a PNG text chunk, a GIF comment, an MP4 comment). An existing file without one is refused.
* A **folder** (a report, exported scenarios or tables) holds a marker file, :data:`MARKER`, that
  lists every file the program wrote there. An existing folder that holds anything else, or that
  is not empty and has no marker, is refused and left untouched. An earlier output is replaced by
  writing the new one beside it and renaming it into place; of the old one, only the files its
  marker lists are removed.

Folders are created with the user's normal permissions (the umask), not the 0700 of a temporary
folder.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from pathlib import Path
from typing import Callable, Iterator

from rescuebots.errors import RescueError

#: The signature inside every output file (followed by a space and the version).
SIGNATURE = "rescuebots-output"
#: The marker file of every output folder: JSON ``{"written_by", "kind", "files"}``.
MARKER = ".rescuebots-output"
#: How much of a file's head and tail is searched for the signature (bytes).
_SNIFF = 1 << 20


def signature() -> str:
    """The signature written into output files: ``rescuebots-output VERSION``."""
    from rescuebots import __version__

    return f"{SIGNATURE} {__version__}"


def _umask_mode(mode: int = 0o777) -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mode & ~mask


def written_by_us(path: Path) -> bool:
    """Whether the file at ``path`` carries this program's signature (in its first or last MiB)."""
    token = SIGNATURE.encode()
    try:
        size = path.stat().st_size
        with open(path, "rb") as f:
            head = f.read(_SNIFF)
            if token in head:
                return True
            if size > _SNIFF:
                f.seek(max(_SNIFF - len(token), size - _SNIFF))
                return token in f.read()
    except OSError:
        return False
    return False


def check_output_file(path: str | Path, option: str = "--out") -> Path:
    """Refuse an output file path that would overwrite something this program did not write.

    Raises:
        RescueError: the path is a folder, its folder is missing, or it holds a file without
            this program's signature.
    """
    p = Path(path)
    if p.is_dir():
        raise RescueError("is a folder; give a file name", source=str(p), field=option)
    if not p.parent.is_dir():
        raise RescueError("its folder does not exist; create it first", source=str(p), field=option)
    if p.is_symlink() or (p.exists() and not p.is_file()):
        raise RescueError("exists and is not a regular file; give a new file name", source=str(p), field=option)
    if p.exists() and not written_by_us(p):
        raise RescueError("exists and was not written by rescuebots; give a new file name (it is left untouched)",
                          source=str(p), field=option)
    return p


def atomic_write(path: str | Path, write: Callable[[Path], None], suffix: str = "", *, option: str | None = None) -> Path:
    """Call ``write(tmp)`` on a temporary file beside ``path``, then move it into place.

    Args:
        path: The file to produce.
        write: Writes the whole content to the path it is given.
        suffix: Appended to the temporary name (for writers that look at the suffix).
        option: When given, ``path`` is checked with :func:`check_output_file` first (a user's
            file is never overwritten); leave it out for files inside a folder being written.

    Raises:
        RescueError: naming ``path`` when the folder cannot be written (full, read-only, missing)
            or when it holds a file this program did not write.
    """
    p = Path(path)
    if option is not None:
        check_output_file(p, option)
    tmp: Path | None = None
    try:
        fd, name = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".part" + suffix, dir=p.parent if str(p.parent) else ".")
        os.close(fd)
        tmp = Path(name)
        write(tmp)
        os.chmod(tmp, _umask_mode(0o666))
        os.replace(tmp, p)
    except OSError as e:
        _unlink(tmp)
        raise RescueError(f"cannot be written ({e.strerror or e})", source=str(p)) from None
    except BaseException:
        _unlink(tmp)
        raise
    return p


def _unlink(path: Path | None) -> None:
    if path is not None:
        try:
            path.unlink()
        except OSError:
            pass


# ---- folders ----------------------------------------------------------------------------------
def _listed(folder: Path) -> set[str] | None:
    """The files the marker of ``folder`` lists (relative, '/'-separated), or None without one."""
    m = folder / MARKER
    if not m.is_file() or m.is_symlink():
        return None
    try:
        data = json.loads(m.read_text(encoding="utf-8"))
        files = data["files"]
        if not (isinstance(data.get("written_by"), str) and data["written_by"].startswith(SIGNATURE)):
            return None
        return {str(f) for f in files} | {MARKER}
    except (OSError, ValueError, KeyError, TypeError):
        return None


def _entries(folder: Path) -> Iterator[tuple[str, bool]]:
    """Every entry below ``folder``, as (relative path, is a real folder), lazily."""
    for root, dirs, files in os.walk(folder, followlinks=False):
        rel = Path(root).relative_to(folder)
        for d in list(dirs):
            full = Path(root) / d
            yield (rel / d).as_posix(), not full.is_symlink()
            if full.is_symlink():
                dirs.remove(d)
        for f in files:
            yield (rel / f).as_posix(), False


def foreign_entry(folder: Path) -> str | None:
    """The first entry of ``folder`` that its marker does not list (None: the folder is ours or empty)."""
    if not folder.exists():
        return None
    listed = _listed(folder)
    parents = {p for f in (listed or ()) for p in (Path(f).parents) if str(p) != "."}
    allowed_dirs = {p.as_posix() for p in parents}
    for rel, is_dir in _entries(folder):
        if listed is None:
            return rel
        if rel in listed or (is_dir and rel in allowed_dirs):
            continue
        return rel
    return None


def check_output_folder(out: str | Path, option: str = "--out") -> Path:
    """Refuse an output folder that exists and holds anything this program did not write there.

    Call it before any long work, so a run is refused at once rather than at its end.

    Raises:
        RescueError: one line naming the folder, the option and the first foreign entry.
    """
    p = Path(out)
    if p.exists() and not p.is_dir():
        raise RescueError("exists and is not a folder; give a folder name", source=str(p), field=option)
    if p.is_symlink():
        raise RescueError("is a symbolic link; give a real folder", source=str(p), field=option)
    bad = foreign_entry(p)
    if bad is not None:
        raise RescueError(f"holds files rescuebots did not write there ({bad!r}); give a new or empty folder (nothing was changed)",
                          source=str(p), field=option)
    return p


def _remove_listed(folder: Path, listed: set[str]) -> None:
    """Remove the listed files of ``folder``, then the folders that are left empty."""
    for rel in sorted(listed, key=lambda r: -r.count("/")):
        f = folder / rel
        if f.is_file() or f.is_symlink():
            f.unlink()
    for root, dirs, files in sorted(os.walk(folder, topdown=False), key=lambda t: -len(t[0])):
        if Path(root) != folder and not os.listdir(root):
            os.rmdir(root)


def write_folder(out: str | Path, fill: Callable[[Path], None], *, kind: str, option: str = "--out") -> Path:
    """Write a whole output folder: ``fill(tmp)`` writes it beside ``out``, then it takes ``out``'s place.

    Args:
        out: The folder to produce. It may be missing, empty, or an earlier output of this program.
        fill: Writes every file of the output into the folder it is given.
        kind: What the folder is (``report``, ``scenarios``, ``tables``), recorded in its marker.
        option: The command-line option, for messages.

    Returns:
        ``out``.

    Raises:
        RescueError: ``out`` holds foreign files (checked again at the end, under the same rule),
            or the disk refused a write; in both cases ``out`` is left as it was.
    """
    from rescuebots import __version__

    p = Path(out)
    check_output_folder(p, option)
    parent = p.parent if str(p.parent) else Path(".")
    try:
        parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{p.name or 'out'}.part-", dir=parent))
        os.chmod(tmp, _umask_mode())
    except OSError as e:
        raise RescueError(f"cannot be written ({e.strerror or e})", source=str(p), field=option) from None
    try:
        fill(tmp)
        files = sorted(rel for rel, is_dir in _entries(tmp) if not is_dir)
        (tmp / MARKER).write_text(json.dumps({"written_by": f"{SIGNATURE} {__version__}", "kind": kind, "files": files}, indent=1) + "\n")
        check_output_folder(p, option)  # nothing foreign appeared while we worked
        _swap(tmp, p)
    except OSError as e:
        shutil.rmtree(tmp, ignore_errors=True)
        raise RescueError(f"cannot be written ({e.strerror or e}); nothing was left half-written", source=str(p), field=option) from None
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return p


def _swap(new: Path, out: Path) -> None:
    """Put the finished folder ``new`` at ``out`` (missing, empty, or an earlier output)."""
    if not out.exists():
        os.replace(new, out)
        return
    old_listed = _listed(out) or set()
    here = out.resolve() == Path.cwd().resolve()
    if here or not any(out.iterdir()):
        # The working folder (which cannot be renamed from under the user), or an empty one:
        # take out the old output's listed files, then move the new files in, marker last.
        _remove_listed(out, old_listed)
        for entry in sorted(new.iterdir(), key=lambda e: e.name == MARKER):
            os.replace(entry, out / entry.name)
        new.rmdir()
        return
    # An earlier output: rename it aside, rename the new one into place, then remove the old
    # one's listed files (and nothing else: an unlisted file would have been refused).
    aside = Path(tempfile.mkdtemp(prefix=f".{out.name}.old-", dir=out.parent))
    aside.rmdir()
    os.replace(out, aside)
    try:
        os.replace(new, out)
    except OSError:
        os.replace(aside, out)
        raise
    _remove_listed(aside, old_listed)
    try:
        aside.rmdir()
    except OSError:
        pass
