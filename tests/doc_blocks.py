"""Run the Python blocks of a documentation page, in order, as a reader would."""

from __future__ import annotations

import contextlib
import io
import re
import shutil
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def run_python_blocks(page: Path, examples: Path, tmp_path: Path, monkeypatch, min_blocks: int = 1) -> dict:
    """Execute every ```python block of ``page`` in one namespace, in a folder holding ``examples/``.

    Returns the namespace, for the test to check what the page computed; ``namespace["_printed"]`` is
    what the blocks printed. Every file the blocks write lands in ``tmp_path``, and each must be one that
    the repository's ``.gitignore`` ignores, for a reader who runs the page in a checkout.
    """
    blocks = re.findall(r"```python\n(.*?)```", page.read_text(encoding="utf-8"), re.S)
    assert len(blocks) >= min_blocks, f"{page.name}: {len(blocks)} Python blocks"
    (tmp_path / "examples").symlink_to(examples.resolve(), target_is_directory=True)
    monkeypatch.chdir(tmp_path)  # the figures a page saves land here
    namespace: dict = {}
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        for block in blocks:
            exec(compile(block, str(page), "exec"), namespace)  # noqa: S102 - our own documentation
    namespace["_printed"] = printed.getvalue()
    assert_ignored_in_a_checkout([p.relative_to(tmp_path) for p in tmp_path.iterdir() if p.name != "examples"])
    return namespace


def assert_ignored_in_a_checkout(paths: list[Path]) -> None:
    """Each of ``paths`` (relative to the repository's root) is ignored by git there (when git is here)."""
    git = shutil.which("git")
    if not paths or git is None or not (ROOT / ".git").exists():
        return
    result = subprocess.run([git, "check-ignore", "--no-index", "-v", "-n", *map(str, paths)], cwd=ROOT,
                            capture_output=True, text=True)
    not_ignored = [line.split("\t")[-1] for line in result.stdout.splitlines() if line.startswith("::")]
    assert not not_ignored, f"the docs write {not_ignored} into the folder they run in: add them to .gitignore"
