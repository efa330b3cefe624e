"""Section 3.8 of the SDT guide, Example 5: ``SpaceRoboticArm.m``.

A vehicle carrying a rigid 6-joint manipulator described by ``Segment1.m`` ...
``Segment6.m`` (each segment is a hub carrying the next one). The model has 12
channels (6 for the hub, 6 joints, in the guide's order: the joints inside a
sub-assembly before the joint that carries it), and it is static since every
link is rigid. The configuration is the guide's ``config = [0 30 120 0 0 0]``
(deg). No figure.

Run it with ``python -m satdyn.sessions.roboticarm``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ._common import (SessionResult, Transcript, examples_directory, format_matrix, format_vector,
                      load_with_globals, session_main, with_joint_angles)

__all__ = ["run", "load_arm", "CONFIG", "find_file"]

TITLE = "3.8 Example 5: SpaceRoboticArm.m"

#: The guide's configuration of the 6 joints (deg).
CONFIG = (0.0, 30.0, 120.0, 0.0, 0.0, 0.0)


def find_file(folder: Path, stem: str) -> Path | None:
    """``<stem>.m``, else ``<stem>.yaml``, in ``folder``; None when neither exists."""
    for suffix in (".m", ".yaml"):
        if (folder / f"{stem}{suffix}").is_file():
            return folder / f"{stem}{suffix}"
    return None


def _chain(appendages, parent=()) -> list[tuple[int, str]]:
    """(depth, path) of every revolute joint, depth counted in revolute joints from the hub."""
    out = []
    for app in appendages:
        path = (*parent, app.name)
        revolute = getattr(app.joint, "type", "") == "revolute"
        depth = sum(1 for _ in parent) + 1
        if revolute:
            out.append((depth, "/".join(path)))
        body = app.body
        if getattr(body, "type", "") == "assembly":
            out += _chain(body.appendages, path)
    return out


def load_arm(path: Path, config=CONFIG):
    """The arm's description in configuration ``config`` (deg), and the lines the file printed.

    Through the file's global ``config`` when the loader takes ``globals=``
    and the file declares it; otherwise the k-th joint down the chain of
    segments gets ``config[k-1]`` on the description (and the printed line
    says so).

    Returns
    -------
    (Spacecraft, list of str)
    """
    import satdyn

    config = [float(c) for c in config]
    if path.suffix == ".m" and "global config" in path.read_text(encoding="utf-8", errors="replace"):
        loaded = load_with_globals(path, {"config": np.array(config).reshape(1, -1)})
        if loaded is not None:
            return loaded
    sc = satdyn.load(path)
    joints = _chain(sc.appendages)
    depths = [d for d, _ in joints]
    if sorted(depths) != list(range(1, len(config) + 1)):
        return sc, [f"(the file's own joint angles: its {len(joints)} joints are not a chain of {len(config)})"]
    by_depth = {d: p for d, p in joints}
    sc = with_joint_angles(sc, {by_depth[k + 1]: c for k, c in enumerate(config)})
    return sc, ["Angular configuration: " + "  ".join(f"{c:g}" for c in config)
                + "   (set on the description's joint angles)"]


def _load_echo(path: Path) -> str:
    """The statement that reads the arm at CONFIG, as a user types it (the transcript runs as printed)."""
    if path.suffix == ".m" and "global config" in path.read_text(encoding="utf-8", errors="replace"):
        return (f"loaded = satdyn.load_with_messages('{path.name}', "
                f"globals={{'config': {[int(c) for c in CONFIG]}}})")
    return f"loaded = satdyn.load_with_messages('{path.name}')   # its own joint angles"


def run(output_dir: str | Path | None = None, examples_dir: str | Path | None = None) -> SessionResult:
    """Run the session of section 3.8 (SpaceRoboticArm); skipped when the file is missing.

    Parameters
    ----------
    output_dir : str or Path, optional
        Unused (the session draws no figure); accepted like the other sessions.
    examples_dir : str or Path, optional
        Folder of the example files; default the repository's ``examples/``.

    Returns
    -------
    SessionResult
        ``values``: ``model``, ``direct`` (a static model), ``config``.
    """
    import satdyn

    t = Transcript("roboticarm", TITLE, output_dir)
    folder = examples_directory(examples_dir)
    path = find_file(folder, "SpaceRoboticArm")
    if path is None:
        return t.skip(f"SpaceRoboticArm.m (or .yaml) not found in {folder}")
    t.cmd("import satdyn")  # the transcript runs as printed
    t.cmd(_load_echo(path) + "\n# global config; mod = main('SpaceRoboticArm')\n"
          "print('\\n'.join(loaded.messages))\nspacecraft = loaded.spacecraft")
    sc, printed = load_arm(path)
    t.out("\n".join(printed))
    model = satdyn.build_model(sc)
    t.cmd("model = satdyn.build_model(spacecraft)\nmodel.channels          # mod.liste_IOs: the 12 channels")
    t.out("\n".join(model.channels))
    t.cmd("model.total_mass, model.total_cg                            # mod.TotalMass, mod.TotalCg")
    t.out(f"{model.total_mass:.6g}")
    t.out(format_vector(model.total_cg))
    t.cmd("Md = model.direct_model(minimal=True)                       # mod.DynamicModel")
    md = model.direct_model(minimal=True)
    if md.nstates == 0:
        n = md.ninputs
        t.out(format_matrix(md.D, [f"y{k + 1}" for k in range(n)], [f"u{k + 1}" for k in range(n)]))
        t.out("Static gain.")
        t.out("% This model is static since all the links are rigid")
    else:
        t.out(f"{md.nstates} states (some bodies are flexible or spinning)")
    t.result.values.update(model=model, direct=md, config=CONFIG)
    return t.result


def main(argv: list[str] | None = None) -> int:
    return session_main(run, argv)


if __name__ == "__main__":
    raise SystemExit(main())
