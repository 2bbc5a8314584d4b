"""Writing output safely: never a partial file, never a file or folder the program did not write.

Two kinds of output, one rule: what exists at the output path is replaced only when this program
wrote it earlier and nobody has changed it since.

* A **file** (a trace, a replay, a timeline, a schema) carries a *seal*: the signature
  :data:`SIGNATURE`, the version and a SHA-256 of the file's own bytes, written into one
  structured field of its format (see :data:`FORMATS`): the ``written_by`` key that opens a
  trace's header line, the ``$comment`` key that opens a schema, the generator meta tag that
  opens the viewer's head, a PNG ``tEXt`` chunk, a GIF comment extension, an MP4 ``©cmt`` atom.
  The hash covers every byte but the digest itself (and, in a PNG, that chunk's CRC). An existing
  file is replaced only when one format's field is where that format puts it and the hash holds:
  a file that merely mentions the signature, or one of ours edited since, is the user's.
* A **folder** (a report, exported scenarios, tables) holds a marker file, :data:`MARKER`, that
  names the output's kind and lists every file written there by its path relative to the folder,
  its size and its SHA-256. An existing folder is reused only when it is empty or when every entry
  in it is a listed file with unchanged content (or a folder on the way to one), and the marker's
  kind is the command's. A marker that lists a path outside its folder (``..``, an absolute path,
  a path through a symbolic link), that is malformed, or that comes from an older format makes
  the whole folder foreign. An earlier output is replaced by writing the new one beside it and
  renaming it into place; of the old one, only listed files whose content still matches are
  removed. The working folder (``--out .``) is refilled in place the same way.

The hashes are not a secret key: whoever can write a marker or a sealed file can also delete the
files beside it. What they rule out is the program itself being turned against its user: a copied
or edited file, or a marker naming files elsewhere, is never removed or overwritten.

Folders are created with the user's normal permissions (the umask), not the 0700 of a temporary
folder.
"""

from __future__ import annotations

import hashlib
import json
import mmap
import os
import re
import shutil
import stat
import struct
import tempfile
import zlib
from dataclasses import dataclass
from pathlib import Path, PurePosixPath
from typing import Callable, Iterator, Sequence

from rescuebots.errors import RescueError

#: The signature inside every output file and marker (followed by a space and the version).
SIGNATURE = "rescuebots-output"
#: The marker file of every output folder: JSON ``{"written_by", "format", "kind", "files"}``.
MARKER = ".rescuebots-output"
#: The marker's format: 2 lists ``{"path", "size", "sha256"}`` per file (1 listed names only).
MARKER_FORMAT = 2
#: The digest written by a writer and filled in when the file is sealed (64 ASCII zeros).
PLACEHOLDER = "0" * 64
#: Largest marker read (bytes): a real one lists a few hundred files.
_MARKER_MAX = 16 << 20
#: Prefix of every temporary file or folder (short: an output name of 250 characters still fits).
_TMP = ".rescuebots-part-"

_SEAL_RE = re.compile(rb"rescuebots-output ([0-9A-Za-z.+!_\-]{1,40}) sha256:([0-9a-f]{64})")


def signature() -> str:
    """The seal a writer puts into an output file: ``rescuebots-output VERSION sha256:000...``.

    The 64 zeros are replaced by the file's hash when :func:`atomic_write` seals it.
    """
    from rescuebots import __version__

    return f"{SIGNATURE} {__version__} sha256:{PLACEHOLDER}"


def _umask_mode(mode: int = 0o777) -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mode & ~mask


# ---- sealed files -------------------------------------------------------------------------------
@dataclass(frozen=True)
class Seal:
    """Where a file's seal is: the digest's byte span and any other spans the hash leaves out.

    Attributes:
        digest: ``(start, end)`` of the 64 hex digits in the file.
        blank: Further ``(start, end)`` spans hashed as zero bytes (a PNG chunk's CRC).
        crc: ``(start, end)`` of the bytes a PNG CRC covers, recomputed after sealing; or None.
    """

    digest: tuple[int, int]
    blank: tuple[tuple[int, int], ...] = ()
    crc: tuple[int, int] | None = None


def _seal_at(data: bytes | mmap.mmap, start: int, limit: int) -> tuple[int, int] | None:
    """The digest span of a seal that starts exactly at ``start`` (and ends before ``limit``)."""
    m = _SEAL_RE.match(bytes(data[start:min(limit, start + 160)]))
    if m is None:
        return None
    return start + m.start(2), start + m.end(2)


def _prefixed(prefix: bytes) -> Callable[[bytes | mmap.mmap], Seal | None]:
    """A text format whose file opens with ``prefix`` followed by the seal and a closing quote."""

    def locate(data: bytes | mmap.mmap) -> Seal | None:
        if data[:len(prefix)] != prefix:
            return None
        span = _seal_at(data, len(prefix), len(data))
        if span is None or data[span[1]:span[1] + 1] != b'"':
            return None
        return Seal(span)

    return locate


def _png(data: bytes | mmap.mmap) -> Seal | None:
    """A PNG whose ``tEXt`` chunk ``Software`` holds the seal (the chunk's CRC is left out)."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    at, n = 8, len(data)
    while at + 12 <= n:
        (length,) = struct.unpack(">I", data[at:at + 4])
        kind = bytes(data[at + 4:at + 8])
        body = at + 8
        end = body + length
        if end + 4 > n:
            return None
        if kind == b"tEXt" and data[body:body + 9] == b"Software\x00":
            span = _seal_at(data, body + 9, end)
            if span is not None and span[1] == end:
                return Seal(span, blank=((end, end + 4),), crc=(at + 4, end))
        if kind == b"IEND":
            return None
        at = end + 4
    return None


def _gif(data: bytes | mmap.mmap) -> Seal | None:
    """A GIF with a comment extension whose first sub-block is the seal."""
    if data[:6] not in (b"GIF87a", b"GIF89a") or len(data) < 13:
        return None
    at, n = 13, len(data)
    flags = data[10]
    if flags & 0x80:
        at += 3 * (2 << (flags & 7))

    def skip_blocks(i: int) -> int:
        while i < n:
            size = data[i]
            i += 1 + size
            if size == 0:
                return i
        return n + 1

    while at < n:
        tag = data[at]
        if tag == 0x3B:  # trailer
            return None
        if tag == 0x21 and at + 2 < n:
            label, size = data[at + 1], data[at + 2]
            if label == 0xFE:
                span = _seal_at(data, at + 3, at + 3 + size)
                if span is not None and span[1] == at + 3 + size:
                    return Seal(span)
            at = skip_blocks(at + 2)
        elif tag == 0x2C and at + 10 <= n:
            lflags = data[at + 9]
            at += 10 + (3 * (2 << (lflags & 7)) if lflags & 0x80 else 0)
            at = skip_blocks(at + 1)  # the LZW code size, then the image data
        else:
            return None
    return None


_MP4_CONTAINERS = {b"moov", b"udta", b"ilst", b"\xa9cmt"}


def _mp4(data: bytes | mmap.mmap) -> Seal | None:
    """An MP4 whose ``moov/udta/meta/ilst/©cmt/data`` atom holds the seal."""
    if data[4:8] != b"ftyp":
        return None

    def boxes(start: int, end: int) -> Iterator[tuple[bytes, int, int]]:
        at = start
        while at + 8 <= end:
            (size,) = struct.unpack(">I", data[at:at + 4])
            kind = bytes(data[at + 4:at + 8])
            head = 8
            if size == 1 and at + 16 <= end:
                (size,) = struct.unpack(">Q", data[at + 8:at + 16])
                head = 16
            elif size == 0:
                size = end - at
            if size < head or at + size > end:
                return
            yield kind, at + head, at + size
            at += size

    def find(start: int, end: int, path: Sequence[bytes]) -> Seal | None:
        for kind, body, stop in boxes(start, end):
            if kind != path[0]:
                continue
            if len(path) == 1:  # the data atom: 4 bytes of type, 4 of locale, then the text
                span = _seal_at(data, body + 8, stop)
                if span is not None and span[1] == stop:
                    return Seal(span)
                continue
            inner = body + 4 if kind == b"meta" else body  # meta is a full box
            found = find(inner, stop, path[1:])
            if found is not None:
                return found
        return None

    return find(0, len(data), [b"moov", b"udta", b"meta", b"ilst", b"\xa9cmt", b"data"])


#: The formats of output files, each finding its seal where that format puts it.
FORMATS: dict[str, Callable[[bytes | mmap.mmap], Seal | None]] = {
    "trace": _prefixed(b'{"type": "header", "written_by": "'),
    "schema": _prefixed(b'{\n  "$comment": "written by '),
    "viewer": _prefixed(b'<!doctype html>\n<html lang="en"><head><meta charset="utf-8"><meta name="generator" content="'),
    "png": _png,
    "gif": _gif,
    "mp4": _mp4,
}


def _digest(data: bytes | mmap.mmap, seal: Seal) -> str:
    """SHA-256 of ``data`` with the seal's digest hashed as ASCII zeros and its blank spans as zero bytes."""
    h = hashlib.sha256()
    at = 0
    spans = sorted([(seal.digest, b"0")] + [(s, b"\0") for s in seal.blank])
    view = memoryview(data) if isinstance(data, bytes) else data
    for (a, b), fill in spans:
        h.update(view[at:a])
        h.update(fill * (b - a))
        at = b
    h.update(view[at:])
    return h.hexdigest()


def _locate(data: bytes | mmap.mmap) -> Seal | None:
    for locate in FORMATS.values():
        seal = locate(data)
        if seal is not None:
            return seal
    return None


def written_by_us(path: Path) -> bool:
    """Whether ``path`` is a regular file of ours, unchanged: a seal in place and its hash holds."""
    try:
        st = os.lstat(path)
        if not stat.S_ISREG(st.st_mode) or st.st_size == 0:
            return False
        with open(path, "rb") as f, mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ) as data:
            seal = _locate(data)
            if seal is None or bytes(data[seal.digest[0]:seal.digest[1]]).decode() != _digest(data, seal):
                return False
            if seal.crc is not None:  # the one span the hash leaves out must be the CRC it is
                a, b = seal.crc
                return bytes(data[b:b + 4]) == struct.pack(">I", zlib.crc32(data[a:b]) & 0xFFFFFFFF)
            return True
    except (OSError, ValueError):
        return False


def seal_file(path: Path) -> None:
    """Fill in the seal of a file just written with :func:`signature` in one of :data:`FORMATS`.

    Raises:
        ValueError: the file holds no unfilled seal where its format puts it (a writer's bug).
    """
    with open(path, "r+b") as f, mmap.mmap(f.fileno(), 0) as data:
        seal = _locate(data)
        if seal is None or bytes(data[seal.digest[0]:seal.digest[1]]) != PLACEHOLDER.encode():
            raise ValueError(f"{path}: no unfilled seal where its format puts one")
        data[seal.digest[0]:seal.digest[1]] = _digest(data, seal).encode()
        if seal.crc is not None:
            a, b = seal.crc
            data[b:b + 4] = struct.pack(">I", zlib.crc32(data[a:b]) & 0xFFFFFFFF)
        data.flush()


def check_output_file(path: str | Path, option: str = "--out") -> Path:
    """Refuse an output file path that would overwrite something this program did not write.

    Raises:
        RescueError: the path is a folder, its folder is missing, or it holds a file that is not
            one of ours unchanged (no seal where its format puts one, or a seal whose hash fails).
    """
    p = Path(path)
    if p.is_dir():
        raise RescueError("is a folder; give a file name", source=str(p), field=option)
    if not (p.parent if str(p.parent) else Path(".")).is_dir():
        raise RescueError("its folder does not exist; create it first", source=str(p), field=option)
    if p.is_symlink() or (p.exists() and not p.is_file()):
        raise RescueError("exists and is not a regular file; give a new file name", source=str(p), field=option)
    if p.exists() and not written_by_us(p):
        raise RescueError("exists and was not written by rescuebots, or was changed since; give a new file name (it is left untouched)",
                          source=str(p), field=option)
    return p


def atomic_write(path: str | Path, write: Callable[[Path], None], suffix: str = "", *, option: str | None = None) -> Path:
    """Call ``write(tmp)`` on a temporary file beside ``path``, then move it into place.

    Args:
        path: The file to produce.
        write: Writes the whole content to the path it is given.
        suffix: Appended to the temporary name (for writers that look at the suffix).
        option: When given, ``path`` is an output file of its own: it is checked with
            :func:`check_output_file` first (a user's file is never overwritten), the writer must
            put :func:`signature` into one of :data:`FORMATS`, and the file is sealed before it
            takes its place. Leave it out for files inside a folder being written.

    Raises:
        RescueError: naming ``path`` when the folder cannot be written (full, read-only, missing)
            or when it holds a file this program did not write.
    """
    p = Path(path)
    if option is not None:
        check_output_file(p, option)
    tmp: Path | None = None
    try:
        fd, name = tempfile.mkstemp(prefix=_TMP, suffix=suffix, dir=p.parent if str(p.parent) else ".")
        os.close(fd)
        tmp = Path(name)
        write(tmp)
        if option is not None:
            seal_file(tmp)
            check_output_file(p, option)  # nothing of the user's appeared there while we worked
        os.chmod(tmp, _umask_mode(0o666))
        os.replace(tmp, p)
    except OSError as e:
        _unlink(tmp)
        raise RescueError(f"cannot be written ({e.strerror or e})", source=str(p), field=option) from None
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
@dataclass(frozen=True)
class Marker:
    """A folder's marker, checked: its kind and its files by relative path, as ``(size, sha256)``."""

    kind: str
    files: dict[str, tuple[int, str]]

    @property
    def dirs(self) -> set[str]:
        """The folders on the way to the listed files (relative, '/'-separated)."""
        return {p.as_posix() for rel in self.files for p in PurePosixPath(rel).parents if str(p) != "."}


def _file_hash(path: Path) -> tuple[int, str] | None:
    """``(size, sha256)`` of a regular file (not a link), or None."""
    try:
        st = os.lstat(path)
        if not stat.S_ISREG(st.st_mode):
            return None
        h = hashlib.sha256()
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
        return st.st_size, h.hexdigest()
    except OSError:
        return None


def _safe_relative(rel: object) -> bool:
    """Whether ``rel`` is a plain relative path inside a folder: no ``..``, root, ``.`` or empty part."""
    if not isinstance(rel, str) or not rel or "\\" in rel or "\0" in rel or rel.startswith("/"):
        return False
    parts = rel.split("/")
    return all(part not in ("", ".", "..") for part in parts) and rel != MARKER and len(rel) < 4096


def read_marker(folder: Path) -> Marker | str:
    """The checked marker of ``folder``, or why it cannot be trusted (a one-line reason).

    A marker is trusted only when it is a regular file holding this program's signature, format
    :data:`MARKER_FORMAT`, a kind, and files each with a plain relative path (see
    :func:`_safe_relative`), a size and a SHA-256. Nothing it lists is looked at here.
    """
    m = folder / MARKER
    try:
        st = os.lstat(m)
    except OSError:
        return "it has no marker"
    if not stat.S_ISREG(st.st_mode):
        return "its marker is not a regular file"
    if st.st_size > _MARKER_MAX:
        return "its marker is too large to be one of rescuebots'"
    try:
        data = json.loads(m.read_bytes().decode("utf-8"))
    except (OSError, ValueError, RecursionError):
        return "its marker is not valid JSON"
    if not isinstance(data, dict) or not (isinstance(data.get("written_by"), str) and data["written_by"].startswith(SIGNATURE + " ")):
        return "its marker was not written by rescuebots"
    if data.get("format") != MARKER_FORMAT:
        return "its marker is of an older format, which names files without their contents"
    kind, files = data.get("kind"), data.get("files")
    if not isinstance(kind, str) or not isinstance(files, list):
        return "its marker has no kind or no list of files"
    out: dict[str, tuple[int, str]] = {}
    for f in files:
        if not isinstance(f, dict) or set(f) != {"path", "size", "sha256"}:
            return "its marker lists a file without exactly a path, a size and a sha256"
        rel, size, sha = f["path"], f["size"], f["sha256"]
        if not _safe_relative(rel):
            return f"its marker lists {rel!r}, which is not a plain path inside the folder"
        if type(size) is not int or size < 0 or not (isinstance(sha, str) and re.fullmatch(r"[0-9a-f]{64}", sha)):
            return f"its marker lists {rel!r} with a malformed size or sha256"
        if rel in out:
            return f"its marker lists {rel!r} twice"
        out[rel] = (size, sha)
    return Marker(kind, out)


def _entries(folder: Path, skip: str | None = None) -> Iterator[tuple[str, str]]:
    """Every entry below ``folder`` as ``(relative path, what)``, lazily; ``what`` is
    ``dir``, ``file``, ``link`` or ``other``. The top-level entry named ``skip`` is left out."""
    for root, dirs, files in os.walk(folder, followlinks=False):
        rel = Path(root).relative_to(folder)
        for name in sorted(dirs + files):
            if skip is not None and root == str(folder) and name == skip:
                if name in dirs:
                    dirs.remove(name)
                continue
            full = Path(root) / name
            try:
                mode = os.lstat(full).st_mode
            except OSError:
                continue
            what = "dir" if stat.S_ISDIR(mode) else "file" if stat.S_ISREG(mode) else "link" if stat.S_ISLNK(mode) else "other"
            if name in dirs and what != "dir":
                dirs.remove(name)
            yield (rel / name).as_posix(), what


def foreign_entry(folder: Path, kind: str | None = None, *, skip: str | None = None) -> str | None:
    """Why ``folder`` is not ours to replace (one phrase naming the first foreign entry), or None.

    Args:
        folder: The output folder (missing, empty, or an earlier output).
        kind: The kind of output about to be written; an earlier output of another kind is refused.
        skip: A top-level entry to leave out (the temporary folder of an in-place write).
    """
    try:
        if not folder.exists() or not any(e.name != skip for e in folder.iterdir()):
            return None
    except OSError as e:
        return f"cannot be read ({e.strerror or e})"
    marker = read_marker(folder)
    if isinstance(marker, str):
        first = next((rel for rel, _ in _entries(folder, skip) if rel != MARKER), MARKER)
        return f"holds files rescuebots did not write there ({first!r}: {marker})"
    dirs = marker.dirs
    for rel, what in _entries(folder, skip):
        if rel == MARKER:
            continue
        if what == "dir" and rel in dirs:
            continue
        if what == "file" and rel in marker.files:
            if _file_hash(folder / rel) != marker.files[rel]:
                return f"holds a file changed since rescuebots wrote it ({rel!r})"
            continue
        return f"holds files rescuebots did not write there ({rel!r})"
    if kind is not None and marker.kind != kind:
        return f"is an earlier rescuebots output of another kind ({marker.kind!r}, not {kind!r})"
    return None


def check_output_folder(out: str | Path, option: str = "--out", kind: str | None = None) -> Path:
    """Refuse an output folder that holds anything this program did not write there, unchanged.

    Call it before any long work, so a run is refused at once rather than at its end.

    Args:
        out: The folder.
        option: The command-line option, for messages.
        kind: The kind of output the command writes (``report``, ``scenarios``, ``tables``).

    Raises:
        RescueError: one line naming the folder, the option and the first foreign entry.
    """
    p = Path(out)
    if p.is_symlink():
        raise RescueError("is a symbolic link; give a real folder", source=str(p), field=option)
    if p.exists() and not p.is_dir():
        raise RescueError("exists and is not a folder; give a folder name", source=str(p), field=option)
    bad = foreign_entry(p, kind)
    if bad is not None:
        raise RescueError(f"{bad}; give a new or empty folder (nothing was changed)", source=str(p), field=option)
    return p


def _remove_listed(folder: Path, marker: Marker | str) -> None:
    """Remove the marker's files from ``folder`` where they are unchanged, then the folders left empty.

    A listed file is removed only through real folders inside ``folder`` and only while its
    content still matches the marker; anything else stays.
    """
    if isinstance(marker, str):
        return
    root = os.path.realpath(folder)
    for rel, want in sorted(marker.files.items(), key=lambda kv: -kv[0].count("/")):
        f = folder / rel
        real = os.path.realpath(f)
        if not real.startswith(root + os.sep) or os.path.dirname(real) != os.path.realpath(f.parent):
            continue
        if any(os.path.islink(folder / q) for q in PurePosixPath(rel).parents if str(q) != "."):
            continue
        if _file_hash(f) == want:
            f.unlink()
    m = folder / MARKER
    if os.path.isfile(m) and not os.path.islink(m):
        m.unlink()
    for rel in sorted(marker.dirs, key=lambda r: -r.count("/")):
        d = folder / rel
        try:
            if d.is_dir() and not d.is_symlink() and not any(d.iterdir()):
                d.rmdir()
        except OSError:
            pass


def marker_files(folder: Path) -> list[dict[str, object]]:
    """The marker's list for the files now in ``folder``: path, size and sha256 of each."""
    out: list[dict[str, object]] = []
    for rel, what in _entries(folder):
        if what == "file" and rel != MARKER:
            h = _file_hash(folder / rel)
            assert h is not None
            out.append({"path": rel, "size": h[0], "sha256": h[1]})
    return out


def _in_place(out: Path) -> bool:
    """Whether ``out`` is the working folder or holds it (it cannot be renamed from under the user)."""
    try:
        here, target = Path.cwd().resolve(), out.resolve()
    except OSError:
        return False
    return here == target or target in here.parents


def write_folder(out: str | Path, fill: Callable[[Path], None], *, kind: str, option: str = "--out") -> Path:
    """Write a whole output folder: ``fill(tmp)`` writes it beside ``out``, then it takes ``out``'s place.

    Args:
        out: The folder to produce. It may be missing, empty, an earlier output of this program of
            the same kind, or the working folder under the same rule.
        fill: Writes every file of the output into the folder it is given.
        kind: What the folder is (``report``, ``scenarios``, ``tables``), recorded in its marker.
        option: The command-line option, for messages.

    Returns:
        ``out``.

    Raises:
        RescueError: ``out`` holds foreign or changed files, or is an output of another kind
            (checked again at the end, under the same rule), or the disk refused a write; in each
            case ``out`` is left as it was.
    """
    from rescuebots import __version__

    p = Path(out)
    check_output_folder(p, option, kind)
    in_place = p.exists() and _in_place(p)
    home = p if in_place else (p.absolute().parent)
    try:
        home.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=_TMP, dir=home))
        os.chmod(tmp, _umask_mode())
    except OSError as e:
        raise RescueError(f"cannot be written ({e.strerror or e})", source=str(p), field=option) from None
    try:
        fill(tmp)
        marker = {"written_by": f"{SIGNATURE} {__version__}", "format": MARKER_FORMAT, "kind": kind, "files": marker_files(tmp)}
        (tmp / MARKER).write_text(json.dumps(marker, indent=1) + "\n")
        bad = foreign_entry(p, kind, skip=tmp.name if in_place else None)  # nothing foreign appeared while we worked
        if bad is not None:
            raise RescueError(f"{bad}; give a new or empty folder (nothing was changed)", source=str(p), field=option)
        if in_place:
            _refill(tmp, p)
        else:
            _swap(tmp, p)
    except OSError as e:
        shutil.rmtree(tmp, ignore_errors=True)
        raise RescueError(f"cannot be written ({e.strerror or e}); nothing was left half-written", source=str(p), field=option) from None
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return p


def _refill(new: Path, out: Path) -> None:
    """Refill ``out`` in place from ``new`` (a folder inside it): the old output's files go, the new ones come in, marker last."""
    _remove_listed(out, read_marker(out))
    for entry in sorted(new.iterdir(), key=lambda e: e.name == MARKER):
        os.replace(entry, out / entry.name)
    new.rmdir()


def _swap(new: Path, out: Path) -> None:
    """Put the finished folder ``new`` at ``out`` (missing, empty, or an earlier output)."""
    if not out.exists():
        os.replace(new, out)
        return
    old = read_marker(out)
    if not any(out.iterdir()):  # the user's empty folder: kept, with its permissions
        _refill(new, out)
        return
    # An earlier output: rename it aside, rename the new one into place, then remove the old
    # one's unchanged listed files (and nothing else: an unlisted file would have been refused).
    aside = Path(tempfile.mkdtemp(prefix=_TMP, dir=new.parent))
    aside.rmdir()
    os.replace(out, aside)
    try:
        os.replace(new, out)
    except OSError:
        os.replace(aside, out)
        raise
    _remove_listed(aside, old)
    try:
        aside.rmdir()
    except OSError:
        pass
