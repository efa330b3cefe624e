"""Where a description may read its sub-files from: one rule for every reader.

A description file (YAML ``file:``, an SDT data file's ``SA{i}.filename``, or any
other file a description names) may only read files inside its *root*: by
default the folder of the top file the user gave, and every folder below it.
A name is resolved beside the file that names it; the resolved path, symbolic
links followed, must lie inside the root, so neither an absolute path, nor
``../``, nor a symbolic link pointing elsewhere can make a data file read a file
the user did not hand over. The root is widened explicitly: ``satdyn.load(path,
subfile_root=folder)`` or ``satdyn model FILE --subfile-root FOLDER``.

Readers call :func:`resolve_subfile` and report its :class:`~satdyn.errors.SubfileError`
as a problem of the field that named the file.
"""

from __future__ import annotations

import os
from pathlib import Path

from ..errors import SubfileError

__all__ = ["resolve_subfile", "subfile_root"]


def subfile_root(top: str | Path, root: str | Path | None = None) -> Path:
    """The folder whose tree the sub-files of ``top`` may come from.

    Parameters
    ----------
    top : str or Path
        The top file the user gave (or the folder of a description given as text).
    root : str or Path, optional
        An explicit, wider root; ``None`` for the folder of ``top``.

    Returns
    -------
    Path
        The root, absolute with symbolic links resolved.

    Examples
    --------
    >>> subfile_root("/data/sat/Spacecraft1.m").name
    'sat'
    """
    if root is not None:
        return Path(root).resolve()
    top = Path(top)
    return (top if top.is_dir() else top.absolute().parent).resolve()


def resolve_subfile(name: str | os.PathLike, base_dir: str | Path, root: str | Path) -> Path:
    """The path of a sub-file named ``name`` in a file of folder ``base_dir``.

    Parameters
    ----------
    name : str or path-like
        The name as the data file gives it, relative to ``base_dir``.
    base_dir : str or Path
        The folder of the file that names the sub-file.
    root : str or Path
        The folder tree sub-files may come from (:func:`subfile_root`).

    Returns
    -------
    Path
        ``base_dir / name`` (not resolved, so messages show what the user wrote).

    Raises
    ------
    SubfileError
        When the name is empty, absolute outside the root, leaves the root
        (``..``, a symbolic link), or names something other than a regular file.
        The message never shows the file's content.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> top = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (top / "wing.yaml").write_text("hub: {}")
    >>> resolve_subfile("wing.yaml", top, top).name
    'wing.yaml'
    >>> try:
    ...     resolve_subfile("../etc/passwd", top, top)
    ... except SubfileError as err:
    ...     print(str(err).split(" (")[0])
    is outside the folder tree of the top file
    """
    text = os.fspath(name)
    if not isinstance(text, str) or not text or "\0" in text:
        raise SubfileError("must be a file name")
    root = Path(root)
    path = Path(base_dir) / text
    try:
        resolved = path.resolve()
    except (OSError, RuntimeError) as err:  # a loop of symbolic links
        raise SubfileError(f"cannot be resolved ({type(err).__name__})") from None
    if not resolved.is_relative_to(root):
        raise SubfileError(
            f"is outside the folder tree of the top file ({root}): sub-files must lie in it; "
            "widen it with subfile_root= or --subfile-root")
    if not resolved.exists():
        raise SubfileError(f"file not found: {path}")
    if resolved.is_dir():
        raise SubfileError(f"is a directory, not a file: {path}")
    if not resolved.is_file():
        raise SubfileError(f"is not a regular file: {path}")
    return path
