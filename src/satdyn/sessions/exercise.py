"""Section 3.10 of the SDT guide, the exercise: the robotic arm holding a debris.

The chaser with its robotic arm (``SpaceRoboticArm.m``) holds Spacecraft1 as a
debris at the point P7 of the end effector (``Segment6.m`` completed with the
debris appendage, ``Spacecraft1.m`` re-written about P7). The session builds the
model of the assembly chaser + arm + debris, lists its channels and modes (the
debris' flexible modes seen through the arm), and writes the singular values
of its inverse model.

The exercise's data file is looked for in the examples folder under the names
of :data:`CANDIDATES` (first match wins; the shipped one is
``Exercise_SpaceRoboticArm.m``, which sets the global ``debris`` that makes
``Segment6.m`` carry ``Spacecraft1_debris.m``); the session is skipped when
none exists.

Run it with ``python -m satdyn.sessions.exercise [-o DIR]``.
"""

from __future__ import annotations

from pathlib import Path

from ._common import SessionResult, Transcript, examples_directory, format_vector, session_main
from .roboticarm import _load_echo, load_arm

__all__ = ["run", "CANDIDATES", "find_exercise"]

TITLE = "3.10 Exercise: the robotic arm holding Spacecraft1 as a debris"

#: File stems tried, in this order, for the exercise's main data file.
CANDIDATES = ("Exercise_SpaceRoboticArm", "SpaceRoboticArmDebris", "SpaceRoboticArm_Debris", "ChaserDebris", "Exercise", "exercise",
              "Exercise3_10", "SpaceRoboticArmWithDebris")


def find_exercise(folder: Path) -> Path | None:
    """The exercise's main file in ``folder`` (``.m`` preferred to ``.yaml``), or None."""
    for stem in CANDIDATES:
        for suffix in (".m", ".yaml"):
            if (folder / f"{stem}{suffix}").is_file():
                return folder / f"{stem}{suffix}"
    return None


def run(output_dir: str | Path | None = None, examples_dir: str | Path | None = None) -> SessionResult:
    """Run the exercise of section 3.10; skipped when its data file is missing.

    Parameters
    ----------
    output_dir : str or Path, optional
        Folder for the figure; none written without it.
    examples_dir : str or Path, optional
        Folder of the example files; default the repository's ``examples/``.

    Returns
    -------
    SessionResult
        ``values``: ``model``, ``inverse`` (minimal), ``modes``.
    """
    import satdyn
    from satdyn.analysis import modes_table, sigma_plot

    t = Transcript("exercise", TITLE, output_dir)
    folder = examples_directory(examples_dir)
    path = find_exercise(folder)
    if path is None:
        return t.skip(f"the exercise's data file ({', '.join(CANDIDATES[:2])}... .m or .yaml) is not in {folder}")
    t.cmd("import satdyn\nfrom satdyn.analysis import modes_table, sigma_plot")  # the transcript runs as printed
    t.cmd(_load_echo(path) + "\n# global config; mod = main('SpaceRoboticArm')   (Segment6 holding the debris)\n"
          "print('\\n'.join(loaded.messages))\nspacecraft = loaded.spacecraft")
    sc, printed = load_arm(path)
    t.out("\n".join(printed))
    model = satdyn.build_model(sc)
    t.cmd("model = satdyn.build_model(spacecraft)\nmodel.channels")
    t.out("\n".join(model.channels))
    t.cmd("model.total_mass, model.total_cg")
    t.out(f"{model.total_mass:.6g}")
    t.out(format_vector(model.total_cg))
    t.cmd("Mi = model.inverse_model(minimal=True)\nprint(modes_table(Mi))   # the debris' modes seen through the arm")
    mi = model.inverse_model(minimal=True)
    modes = modes_table(mi)
    t.out(modes)
    t.cmd("sigma_plot(Mi)")
    fig = sigma_plot(mi, title="Chaser + arm + debris: singular values of the inverse dynamics model")
    t.figure(fig, "fig3_10_exercise_sigma.png")
    t.result.values.update(model=model, inverse=mi, modes=modes)
    return t.result


def main(argv: list[str] | None = None) -> int:
    return session_main(run, argv)


if __name__ == "__main__":
    raise SystemExit(main())
