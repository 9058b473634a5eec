"""Write a report directory atomically: HTML, LaTeX + figure PDFs, and the compiled PDF.

No equation of the paper is implemented here.

The report is rendered into a temporary directory beside ``out_dir`` and renamed into place
only when every requested format is complete, so an existing report survives a failed run.
A directory is only ever replaced if it is empty or carries the marker file
:data:`MARKER` that this module writes (it will not delete a directory it did not make).

The temporary directory and the backup of the replaced report are hidden siblings named
after the process that made them, ``.<out>.tmp-<pid>-<hex>`` and ``.<out>.old-<pid>-<hex>``.
A run killed before it could remove them (``kill -9``) leaves them behind; the next run into
the same directory removes those of processes that no longer exist (and puts a backup back
in place if the kill came between the two renames of the swap).

The PDF is reproducible: pdfTeX gets a fixed date (``SOURCE_DATE_EPOCH``,
``FORCE_SOURCE_DATE``), and the template omits the info dates and sets an empty trailer id.
"""

from __future__ import annotations

import os
import re
import secrets
import shutil
import signal
import stat
import subprocess
import time
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import Any

from ftvib.model.errors import InputError
from ftvib.reports.context import normalize_context
from ftvib.reports.render import html_from_model, render_figures, tex_from_model

#: The formats :func:`write_report` knows.
FORMATS: frozenset[str] = frozenset({"html", "tex", "pdf"})
#: Marker file in every report directory; only such directories are replaced.
MARKER = ".ftvib-report"
#: Seconds a LaTeX build may take.
LATEX_TIMEOUT_S = 300.0
#: The LaTeX build command (run in the report's temporary directory).
LATEXMK_COMMAND = (
    "latexmk",
    "-pdf",
    "-norc",
    "-interaction=nonstopmode",
    "-halt-on-error",
    "-file-line-error",
    "-outdir=_latex",
    "report.tex",
)
#: A fixed date for pdfTeX, so the PDF is reproducible (pdfTeX honours SOURCE_DATE_EPOCH).
_LATEX_ENV = {"SOURCE_DATE_EPOCH": "1104537600", "FORCE_SOURCE_DATE": "1"}

_MARKER_TEXT = (
    "This directory was written by `ftvib report`. The next run into it replaces it as a whole.\n"
)


class ReportBuildError(InputError):
    """The LaTeX build failed or timed out; ``log`` is the path of the kept build log."""

    def __init__(self, problem: str, log: Path | None = None) -> None:
        super().__init__("--format", problem)
        self.log = log


def check_formats(formats: Iterable[str]) -> frozenset[str]:
    """Validate requested formats; raise ``InputError("--format", ...)`` if unusable."""
    fmts = frozenset(formats)
    if not fmts:
        raise InputError("--format", "no output format requested; choose from html, tex, pdf")
    unknown = sorted(fmts - FORMATS)
    if unknown:
        raise InputError("--format", f"unknown format {unknown[0]!r}; choose from html, tex, pdf")
    if "pdf" in fmts and not latex_available():
        raise InputError("--format", "pdf needs latexmk and pdflatex, which are not installed")
    return fmts


def latex_available() -> bool:
    """Return whether ``latexmk`` and ``pdflatex`` are on ``PATH``."""
    return shutil.which("latexmk") is not None and shutil.which("pdflatex") is not None


def _owned(path: Path) -> bool:
    try:
        return path.lstat().st_uid == os.geteuid()
    except OSError:
        return False


def check_out_dir(out: Path | str) -> Path:
    """Refuse an unusable report directory ``out``; return its absolute path.

    Called before anything is computed.  Missing parent directories are created.

    Raises
    ------
    ftvib.model.errors.InputError
        ``--out``: a symbolic link or a file, a non-empty directory ftvib did not write, a
        report directory that cannot be removed (another user's, read-only), or a parent
        in which this user cannot create a directory.
    """
    out_dir = Path(out).absolute()
    if out_dir.is_symlink():
        raise InputError("--out", f"{out_dir} is a symbolic link; give the directory itself")
    if out_dir.exists() and not out_dir.is_dir():
        raise InputError("--out", f"{out_dir} exists and is not a directory")
    if out_dir.is_dir() and any(out_dir.iterdir()) and not (out_dir / MARKER).is_file():
        raise InputError(
            "--out",
            f"{out_dir} is a non-empty directory that ftvib did not write (no {MARKER}); "
            "refusing to replace it, choose a new directory",
        )
    if out_dir.is_dir() and not os.access(out_dir, os.W_OK | os.X_OK) and not _owned(out_dir):
        raise InputError("--out", f"cannot replace {out_dir}: it is not writable by this user")
    parent = out_dir.parent
    try:
        parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError("--out", f"cannot create {parent}: {exc.strerror or exc}") from exc
    if not os.access(parent, os.W_OK | os.X_OK):
        raise InputError("--out", f"cannot write in {parent}")
    return out_dir


#: A temporary sibling: ``.<out>.<tag>-<pid>-<hex>`` (``.<out>.<tag>-<hex>`` before pids).
_SIBLING = re.compile(r"^\.(?P<out>.+)\.(?P<tag>tmp|old)-(?:(?P<pid>[0-9]+)-)?[0-9a-f]{8}$")
#: Age after which a sibling without a pid (written by an older ftvib) counts as stale, s.
LEGACY_STALE_S = 86400.0


def _alive(pid: int) -> bool:
    """Whether process ``pid`` exists (another user's counts)."""
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _stale(path: Path, pid: str | None) -> bool:
    if pid is not None:
        return not _alive(int(pid))
    try:
        return time.time() - path.lstat().st_mtime > LEGACY_STALE_S
    except OSError:
        return False


def remove_tree(path: Path) -> None:
    """Delete ``path`` (a directory this user owns), also where it was made read-only."""

    def make_writable(func, failed, _exc) -> None:  # type: ignore[no-untyped-def]
        target = Path(failed)
        for p in (target.parent, target):
            try:
                if p.is_dir() and not p.is_symlink():
                    os.chmod(p, stat.S_IMODE(p.lstat().st_mode) | stat.S_IRWXU)
            except OSError:
                pass
        if target.exists() or target.is_symlink():
            func(failed)

    shutil.rmtree(path, onerror=make_writable)


def remove_stale(out_dir: Path) -> list[Path]:
    """Remove the temporary siblings of ``out_dir`` whose process is gone; return them.

    A stale backup (``.old-``) is put back as ``out_dir`` if ``out_dir`` is missing: the
    run that made it was killed between moving the old report away and moving the new one in.
    """
    removed: list[Path] = []
    try:
        entries = sorted(out_dir.parent.iterdir())
    except OSError:
        return removed
    for path in entries:
        m = _SIBLING.match(path.name)
        if not m or m["out"] != out_dir.name or not path.is_dir() or path.is_symlink():
            continue
        if not _owned(path) or not _stale(path, m["pid"]):
            continue
        if m["tag"] == "old" and not out_dir.exists() and (path / MARKER).is_file():
            os.rename(path, out_dir)
            continue
        try:
            remove_tree(path)
        except OSError:
            continue  # still in use by an orphaned child; the next run tries again
        removed.append(path)
    return removed


def _make_sibling_dir(out_dir: Path, tag: str) -> Path:
    """Create a fresh hidden directory beside ``out_dir`` (mode from the umask)."""
    for _ in range(100):
        path = out_dir.parent / f".{out_dir.name}.{tag}-{os.getpid()}-{secrets.token_hex(4)}"
        try:
            path.mkdir()
        except FileExistsError:
            continue
        except OSError as exc:
            raise InputError("--out", f"cannot write in {out_dir.parent}: {exc}") from exc
        return path
    raise InputError("--out", f"cannot create a temporary directory in {out_dir.parent}")


def _kill_group(proc: subprocess.Popen[bytes]) -> None:
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait()


def build_pdf(build_dir: Path, timeout: float = LATEX_TIMEOUT_S) -> Path:
    """Compile ``build_dir/report.tex`` with latexmk; return the path of ``report.pdf``.

    The build files go to ``build_dir/_latex`` and are removed on success.

    Raises
    ------
    ReportBuildError
        When latexmk fails or exceeds ``timeout``; the message names the log file.
    """
    latex_dir = build_dir / "_latex"
    log = latex_dir / "report.log"
    env = {**os.environ, **_LATEX_ENV}
    proc = subprocess.Popen(
        LATEXMK_COMMAND,
        cwd=build_dir,
        env=env,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        start_new_session=True,
    )
    try:
        output, _ = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        _kill_group(proc)
        raise ReportBuildError(f"pdf: latexmk took longer than {timeout:g} s", log) from None
    except BaseException:
        _kill_group(proc)
        raise
    pdf = latex_dir / "report.pdf"
    if proc.returncode != 0 or not pdf.is_file():
        latex_dir.mkdir(exist_ok=True)
        (latex_dir / "latexmk-output.txt").write_bytes(output)
        raise ReportBuildError(f"pdf: LaTeX failed (latexmk exit {proc.returncode})", log)
    final = build_dir / "report.pdf"
    os.replace(pdf, final)
    shutil.rmtree(latex_dir)
    return final


def _keep_failed_build(tmp: Path, out_dir: Path, err: ReportBuildError) -> ReportBuildError:
    """Move a failed build next to ``out_dir`` as ``<name>.failed`` and name its log."""
    failed = out_dir.with_name(out_dir.name + ".failed")
    kept = tmp
    if not failed.exists() or (failed / MARKER).is_file():
        if failed.exists():
            shutil.rmtree(failed)
        os.rename(tmp, failed)
        kept = failed
    log = kept / "_latex" / "report.log"
    where = log if log.is_file() else kept / "_latex" / "latexmk-output.txt"
    return ReportBuildError(f"{err.problem}; see {where}", where)


def _swap_into_place(tmp: Path, out_dir: Path) -> None:
    """Rename ``tmp`` to ``out_dir``, replacing an existing report only at the very end."""
    if not out_dir.exists():
        os.rename(tmp, out_dir)
        return
    backup = _make_sibling_dir(out_dir, "old")
    backup.rmdir()
    os.rename(out_dir, backup)
    try:
        os.rename(tmp, out_dir)
    except BaseException:
        os.rename(backup, out_dir)
        raise
    remove_tree(backup)


def write_report(
    out_dir: Path | str,
    context: Mapping[str, Any],
    formats: Iterable[str],
    progress: Callable[[str], None] | None = None,
) -> dict[str, Path]:
    """Render ``context`` into the directory ``out_dir``.

    Parameters
    ----------
    out_dir
        Report directory: created, or replaced as a whole if it holds an earlier report.
    context
        The report context (see :mod:`ftvib.reports.context`).
    formats
        A subset of ``{"html", "tex", "pdf"}``: ``report.html`` (self-contained),
        ``report.tex`` with ``<figure>.pdf`` beside it, ``report.pdf`` (latexmk).
    progress
        Called with a short message before each step.

    Returns
    -------
    dict
        ``{format: path}`` of the main file of each format, inside ``out_dir``.

    Raises
    ------
    ftvib.model.errors.InputError
        ``--format`` for an unknown format or pdf without latexmk/pdflatex (checked before
        anything is rendered); ``--out`` for an unusable output directory.
    ReportBuildError
        When LaTeX fails; the failed build is kept as ``<out_dir>.failed`` and the message
        names its log.  ``out_dir`` is left as it was.
    """
    say = progress or (lambda _msg: None)
    fmts = check_formats(formats)
    out_dir = check_out_dir(out_dir)
    remove_stale(out_dir)
    model = normalize_context(context)
    need_tex = bool(fmts & {"tex", "pdf"})

    tmp = _make_sibling_dir(out_dir, "tmp")
    keep_tmp = False
    try:
        figures = render_figures(model, svg="html" in fmts, pdf=need_tex, progress=say)
        (tmp / MARKER).write_text(_MARKER_TEXT, encoding="utf-8")
        if "html" in fmts:
            say("writing report.html")
            html = html_from_model(model, figures)
            for name, data in figures.svg.items():
                (tmp / name).write_bytes(data)
            (tmp / "report.html").write_bytes(html.encode("utf-8"))
        if need_tex:
            say("writing report.tex")
            tex = tex_from_model(model)
            for name, data in figures.pdf.items():
                (tmp / name).write_bytes(data)
            (tmp / "report.tex").write_bytes(tex.encode("utf-8"))
        if "pdf" in fmts:
            say("running latexmk")
            try:
                build_pdf(tmp)
            except ReportBuildError as err:
                kept = _keep_failed_build(tmp, out_dir, err)
                keep_tmp = tmp.exists()
                raise kept from None
            if "tex" not in fmts:
                (tmp / "report.tex").unlink()
                for name in figures.pdf:
                    (tmp / name).unlink()
        say(f"writing {out_dir}")
        _swap_into_place(tmp, out_dir)
    finally:
        if tmp.exists() and not keep_tmp:
            remove_tree(tmp)
    names = {"html": "report.html", "tex": "report.tex", "pdf": "report.pdf"}
    return {f: out_dir / names[f] for f in sorted(fmts)}
