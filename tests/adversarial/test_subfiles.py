"""Sub-files come only from the top file's folder tree: no '..', no absolute path, no
symbolic link leaving it, for YAML and SDT files alike; widened only on request."""

from __future__ import annotations

import os
import shutil

import pytest

import satdyn
from satdyn.description.files import resolve_subfile
from satdyn.errors import DescriptionError, SubfileError

EXAMPLES = satdyn.EXAMPLES
SECRET = "hunter2-credential"


@pytest.fixture
def tree(tmp_path):
    """tmp/data holds the arm (YAML and .m); tmp/outside holds a 'credentials' file."""
    data, outside = tmp_path / "data", tmp_path / "outside"
    data.mkdir()
    outside.mkdir()
    for name in ["SpaceRoboticArm.yaml", "Exercise_SpaceRoboticArm.m", "Spacecraft1_debris.m",
                 *(f"Segment{k}.{ext}" for k in range(1, 7) for ext in ("yaml", "m"))]:
        shutil.copy(EXAMPLES / name, data / name)
    (outside / "secret.m").write_text(f"password = {SECRET}\n")
    (outside / "secret.yaml").write_text(f"password: {SECRET}\n")
    shutil.copy(EXAMPLES / "Segment1.yaml", outside / "Segment1.yaml")
    return data, outside


def _error(path, **options) -> str:
    with pytest.raises(DescriptionError) as info:
        satdyn.load(path, **options)
    return str(info.value)


def test_the_examples_load_from_a_copy(tree):
    data, _ = tree
    assert len(satdyn.load(data / "SpaceRoboticArm.yaml").appendages) == 1
    assert len(satdyn.load(data / "Exercise_SpaceRoboticArm.m").appendages) == 1


@pytest.mark.parametrize("name", ["../outside/Segment1.yaml", "{outside}/Segment1.yaml", "sub/../../outside/x.yaml"])
def test_yaml_file_outside_the_tree_is_refused(tree, name):
    data, outside = tree
    top = data / "SpaceRoboticArm.yaml"
    top.write_text(top.read_text().replace("file: Segment1.yaml", f"file: {name.format(outside=outside)}"))
    message = _error(top)
    assert "appendages[0].body.file: is outside the folder tree of the top file" in message
    assert "--subfile-root" in message


@pytest.mark.skipif(not hasattr(os, "symlink"), reason="no symbolic links")
@pytest.mark.parametrize("kind", ["yaml", "m"])
def test_symlink_leaving_the_tree_is_refused_and_content_never_shown(tree, kind):
    data, outside = tree
    top = data / ("SpaceRoboticArm.yaml" if kind == "yaml" else "Exercise_SpaceRoboticArm.m")
    (data / f"Segment1.{kind}").unlink()
    (data / f"Segment1.{kind}").symlink_to(outside / f"secret.{kind}")
    message = _error(top)
    assert "is outside the folder tree of the top file" in message
    assert SECRET not in message


@pytest.mark.skipif(not hasattr(os, "symlink"), reason="no symbolic links")
def test_symlink_inside_the_tree_is_followed(tree):
    data, _ = tree
    (data / "parts").mkdir()
    (data / "Segment1.yaml").rename(data / "parts" / "Segment1.yaml")
    (data / "Segment1.yaml").symlink_to(data / "parts" / "Segment1.yaml")
    assert satdyn.load(data / "SpaceRoboticArm.yaml").appendages[0].name == "Link#1"


def test_subfile_root_widens_the_rule(tree):
    data, outside = tree
    top = data / "SpaceRoboticArm.yaml"
    top.write_text(top.read_text().replace("file: Segment1.yaml", "file: ../outside/Segment1.yaml"))
    # Segment1 names Segment2 beside itself, which is missing in outside/: found through the widened root
    message = _error(top, subfile_root=data.parent)
    assert "outside the folder tree" not in message and "file not found" in message


def test_directory_and_missing_file_are_told_apart(tree):
    data, _ = tree
    (data / "parts").mkdir()
    top = data / "SpaceRoboticArm.yaml"
    top.write_text(top.read_text().replace("file: Segment1.yaml", "file: parts"))
    assert "is a directory, not a file" in _error(top)
    assert "is a directory, not a file" in _error(data)
    assert "file not found" in _error(data / "nothing.yaml")


def test_resolve_subfile_is_the_one_rule(tmp_path):
    (tmp_path / "a.yaml").write_text("x: 1")
    assert resolve_subfile("a.yaml", tmp_path, tmp_path) == tmp_path / "a.yaml"
    for name in ["", "../a.yaml", "/etc/passwd", "a\0b"]:
        with pytest.raises(SubfileError):
            resolve_subfile(name, tmp_path, tmp_path)


def test_yaml_fan_out_is_bounded(tmp_path):
    """25 files each using the next one twice: 2**25 bodies, refused at the body limit."""
    hub = "hub: {name: H, mass: 1, cg: [0, 0, 0], inertia: {xx: 1, yy: 1, zz: 1}}\n"
    use = "  - {{name: A{k}, anchor: [0, 0, 0], body: {{type: assembly, file: f{n}.yaml}}}}\n"
    for n in range(25):
        body = hub + "appendages:\n"
        if n < 24:
            body += use.format(k=1, n=n + 1) + use.format(k=2, n=n + 1)
        else:
            body += "  - {name: R, anchor: [0, 0, 0], body: {type: rigid, mass: 1, cg: [0, 0, 0], " \
                    "inertia: {xx: 1, yy: 1, zz: 1}}}\n"
        (tmp_path / f"f{n}.yaml").write_text(body)
    message = _error(tmp_path / "f0.yaml")
    assert "more than 10,000 bodies" in message and "max_bodies" in message
