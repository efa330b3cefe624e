"""The ``satdyn`` command: parse -> call the library -> render -> exit code.

Commands: ``model`` (summary), ``export`` (matrices to .mat/.npz/.json),
``plot`` (singular values, Bode, impulse and step responses to an image),
``demo`` (the guide's sessions, :mod:`satdyn.sessions`) and ``sample`` (Monte
Carlo over the uncertain parameters, :mod:`satdyn.cli_sample`).

Exit status: 0 on success, 1 for invalid input (the message says what and
where, without a traceback), 2 for a usage error.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import warnings
from pathlib import Path

import numpy as np

from . import __version__
from .errors import SatdynError

__all__ = ["main"]

_AT_HELP = ("reference point of the model: G (centre of mass, default), O (hub reference point), "
            "B or the hub's name (hub centre of mass), an appendage name (its anchor), or coordinates x,y,z in the hub frame (m)")


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="satdyn",
        description="Linear dynamics models of spacecraft (hub + flexible appendages, joints, "
                    "spinning rotors) from a YAML description or an SDT .m data file.",
        epilog="Run 'satdyn COMMAND --help' for the options of a command.",
    )
    parser.add_argument("--version", action="version", version=f"satdyn {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    model = sub.add_parser(
        "model", help="print the mass properties, channels and modes of a spacecraft",
        description="Build the direct and inverse dynamics models of a spacecraft and print a summary: "
                    "mass, centre of mass, inertia at G, channels, and the modes of both models "
                    "(eigenvalue, damping, frequency in rad/s, like MATLAB's damp).")
    _common(model)
    model.add_argument("--json", action="store_true",
                       help="print the model as JSON (format satdyn-model-1, see the README) instead")

    export = sub.add_parser(
        "export", help="write the model matrices and channel labels to .mat, .npz or .json",
        description="Write the direct and inverse models (A, B, C, D), the channel labels and the mass "
                    "properties. A .mat file loads in MATLAB and Octave.")
    _common(export)
    export.add_argument("-o", "--output", required=True, metavar="OUT",
                        help="output file: .mat, .npz or .json")
    export.add_argument("--lft", action="store_true",
                        help="write the LFTs of the uncertain models instead (generalised plant M and the "
                             "parameters, format satdyn-lft-1; a .mat rebuilds the uss in MATLAB, see "
                             "docs/uncertainty.md)")

    plot = sub.add_parser(
        "plot", help="draw singular values, a Bode diagram, impulse or step responses to an image file",
        description="Draw a figure of the inverse (default) or direct dynamics model and write it to a file "
                    "(.png, .pdf, .svg). Channels are numbered from 1 as 'satdyn model' lists them, or named by "
                    "their label ('Rot. X Platform') or signal name ('torque_x'). Defaults: --sigma and --bode "
                    "use every channel (--bode: each channel's input to its own output); --impulse and --step "
                    "apply the input of channel 1 (a force along x at the reference point, for the inverse "
                    "model) and show every output, integrated twice for the inverse model (positions in m, "
                    "angles in rad). Figure 3.2 of the guide: "
                    "satdyn plot Spacecraft2.m --impulse --inputs 1 --outputs 7 --tfinal 3 -o fig.png")
    _common(plot)
    kind = plot.add_mutually_exclusive_group(required=True)
    for flag, text in (("--sigma", "singular values over frequency (MATLAB's sigma)"),
                       ("--bode", "Bode diagram (magnitude, phase)"),
                       ("--impulse", "impulse responses (MATLAB's impulse)"),
                       ("--step", "step responses (MATLAB's step)")):
        kind.add_argument(flag, dest="kind", action="store_const", const=flag[2:], help=text)
    plot.add_argument("-o", "--output", required=True, metavar="OUT", help="image file: .png, .pdf, .svg ...")
    plot.add_argument("--model", choices=("inverse", "direct"), default="inverse",
                      help="inverse (forces -> accelerations, default) or direct (accelerations -> forces)")
    plot.add_argument("--channels", metavar="LIST", type=_channel_list,
                      help="channels for both inputs and outputs: numbers from 1, ranges 4:10, labels, "
                           "comma-separated (default: see above)")
    plot.add_argument("--inputs", metavar="LIST", type=_channel_list, help="input channels (overrides --channels)")
    plot.add_argument("--outputs", metavar="LIST", type=_channel_list,
                      help="output channels (overrides --channels)")
    plot.add_argument("--tfinal", metavar="T", type=float, help="final time of --impulse/--step (s)")
    plot.add_argument("--integrate", metavar="N", type=int, choices=(0, 1, 2),
                      help="integrate the outputs N times for --impulse/--step (default 2 for the inverse "
                           "model: positions and angles; 0 for the direct model)")
    plot.add_argument("--title", metavar="TEXT", help="title of the figure")
    plot.add_argument("--samples", metavar="N", type=int,
                      help="with --sigma, for a description with uncertain parameters: the singular values of N "
                           "random samples, their envelope and the nominal curve (the guide's Figure 3.8)")
    plot.add_argument("--seed", metavar="S", type=int, default=0, help="random seed of --samples (default 0)")

    from .sessions import SESSIONS

    demo = sub.add_parser(
        "demo", help="run the SDT guide's sessions (sections 3.4-3.10) and write their figures",
        description="Run the sessions of the SDT guide with the example files (satdyn.sessions), print "
                    "what each shows and write the figures (3.1, 3.2, 3.3, 3.6, 3.8 ...). A session whose "
                    "example file is missing is reported as skipped.")
    demo.add_argument("-o", "--output", default="satdyn-demo", metavar="DIR",
                      help="folder for the figures (default: satdyn-demo)")
    demo.add_argument("--examples", metavar="DIR",
                      help="folder of the example files (default: the repository's examples/, or $SATDYN_EXAMPLES)")
    demo.add_argument("--only", metavar="NAME", nargs="+",
                      help="run only these sessions (" + " ".join(SESSIONS) + ")")
    demo.add_argument("--debug", action="store_true", help="show the Python traceback on errors")
    from .cli_sample import add_sample_parser

    add_sample_parser(sub)
    return parser


def _common(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("file", metavar="FILE", help="spacecraft description: .yaml/.yml or SDT .m data file")
    parser.add_argument("--at", default="G", metavar="POINT", help=_AT_HELP)
    parser.add_argument("--minreal", action="store_true",
                        help="minimal realisations (remove uncontrollable/unobservable states)")
    parser.add_argument("--set", dest="globals", action="append", default=[], metavar="NAME=VALUE",
                        type=_global_assignment,
                        help="give a global variable of an SDT .m file (repeatable): a number or a MATLAB "
                             "vector, e.g. --set angles=[10,20,-5,-25]")
    parser.add_argument("--debug", action="store_true", help="show the Python traceback on errors")


_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def parse_matlab_value(text: str):
    """A number or a MATLAB numeric matrix literal (``[10,20,-5,-25]``, ``[1 2; 3 4]``, ``[10;20]``).

    Returns a float, or a 2-D float array shaped as MATLAB would (a row
    vector is 1 x n, a column n x 1).

    Examples
    --------
    >>> parse_matlab_value("[10,20,-5,-25]").shape, parse_matlab_value("[1;2]").shape
    ((1, 4), (2, 1))
    >>> parse_matlab_value("-2.5e1")
    -25.0
    """
    t = text.strip()
    if re.fullmatch(_NUMBER, t):
        return float(t)
    if not (t.startswith("[") and t.endswith("]")):
        raise ValueError(f"expected a number or a MATLAB vector such as [10,20,-5,-25]; got {text!r}")
    body = t[1:-1].strip()
    if not body:
        return np.zeros((0, 0))
    rows = []
    for row in re.split(r"[;\n]", body):
        items = [x for x in re.split(r"[,\s]+", row.strip()) if x]
        bad = [x for x in items if not re.fullmatch(_NUMBER, x)]
        if bad:
            raise ValueError(f"only numbers can appear in a --set value; got {bad[0]!r} in {text!r}")
        rows.append([float(x) for x in items])
    if len({len(r) for r in rows}) != 1:
        raise ValueError(f"the rows of {text!r} have different lengths")
    return np.array(rows)


def _global_assignment(text: str):
    name, sep, value = text.partition("=")
    name = name.strip()
    if not sep or not re.fullmatch(r"[A-Za-z]\w*", name):
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE with NAME a MATLAB variable name; got {text!r}")
    try:
        return name, parse_matlab_value(value)
    except ValueError as err:
        raise argparse.ArgumentTypeError(str(err)) from None


def _channel_list(text: str) -> list:
    """``"1,3,5"``, ``"4:10"``, labels or signal names -> a list of ints (1-based) and names."""
    out: list = []
    for item in (x.strip() for x in text.split(",")):
        if not item:
            continue
        m = re.fullmatch(r"(\d+)\s*:\s*(\d+)", item)
        if m:
            lo, hi = int(m.group(1)), int(m.group(2))
            if hi < lo:
                raise argparse.ArgumentTypeError(f"empty range {item!r}")
            out += list(range(lo, hi + 1))
        elif item.isdigit():
            out.append(int(item))
        else:
            out.append(item)
    if not out:
        raise argparse.ArgumentTypeError(f"no channel in {text!r}")
    return out


def _point(text: str):
    parts = text.split(",")
    if len(parts) == 3:
        try:
            return [float(p) for p in parts]
        except ValueError:
            pass
    return text


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    parser = _parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 2
    try:
        return _run(args)
    except SatdynError as err:
        if args.debug:
            raise
        print(f"satdyn: error: {err}", file=sys.stderr)
        return 1
    except BrokenPipeError:  # output piped into a command that stopped reading (head)
        sys.stderr.close()
        return 0
    except OSError as err:
        if args.debug:
            raise
        print(f"satdyn: error: {err}", file=sys.stderr)
        return 1


def _load(args):
    """Read the description (with the ``--set`` globals): ``(spacecraft, lines the .m files printed)``."""
    from .description import loading

    globals_ = dict(args.globals)
    if globals_ and Path(args.file).suffix.lower() != ".m":
        raise _UsageError(f"--set gives the global variables of an SDT .m data file; {args.file} is not one")
    with_messages = getattr(loading, "load_with_messages", None)
    try:
        if with_messages is not None:
            result = with_messages(args.file, globals=globals_ or None)
            return result.spacecraft, list(result.messages)
        return (loading.load(args.file, globals=globals_) if globals_ else loading.load(args.file)), []
    except TypeError as err:
        if "globals" not in str(err):
            raise
        raise _UsageError("--set needs an SDT reader that takes global variables (satdyn.load(..., globals=...)); "
                          "this version of satdyn has none") from None


class _UsageError(Exception):
    """A problem with the command line itself that the argument parser cannot see (exit 1)."""


def _run(args) -> int:
    if args.command == "demo":
        return _demo(args)
    if args.command == "sample":
        from .cli_sample import run_sample

        return run_sample(args)
    try:
        spacecraft, messages = _load(args)
    except _UsageError as err:
        print(f"satdyn: error: {err}", file=sys.stderr)
        return 1
    # what the SDT data files print (disp, fprintf), as MATLAB shows it; never into the JSON
    for line in messages:
        print(line, file=sys.stderr if getattr(args, "json", False) else sys.stdout)
    from .export import model_dict, write_model
    from .model import build_model

    if spacecraft.name is None:
        spacecraft = spacecraft.model_copy(update={"name": Path(args.file).stem})
    model = build_model(spacecraft, at=_point(args.at))
    if args.command == "plot":
        return _plot(args, model)
    if args.command == "export":
        try:
            path = _export_lft(args, spacecraft) if args.lft else write_model(model, args.output,
                                                                                minimal=args.minreal)
        except ValueError as err:
            print(f"satdyn: error: {err}", file=sys.stderr)
            return 1
        print(f"wrote {path}")
        return 0
    if args.json:
        doc = model_dict(model, minimal=args.minreal)
        if spacecraft.uncertain:
            doc["uncertain_parameters"] = [
                {"name": p.name, "nominal": p.nominal, "low": p.low, "high": p.high, "paths": list(p.paths)}
                for p in _parameters(spacecraft)]
        print(json.dumps(doc))
        return 0
    print(render_summary(model, args.file, minimal=args.minreal))
    return 0


def _parameters(spacecraft):
    from .uncertain.parameters import parameters_of

    return parameters_of(spacecraft)


def _export_lft(args, spacecraft) -> Path:
    if not spacecraft.uncertain:
        raise ValueError(f"{args.file}: --lft needs uncertain parameters; the description has none")
    if args.minreal:
        raise ValueError("--lft writes the full realisation: --minreal does not apply")
    from .uncertain import uncertain_model
    from .uncertain.export import write_lft

    return write_lft(uncertain_model(spacecraft, at=_point(args.at)), args.output)


def _unit(signal: str, integrations: int = 0) -> str:
    """Unit of a model signal (satdyn's names), after ``integrations`` time integrations."""
    if signal.startswith(("ang_accel", "joint_accel")):
        return ("rad/s\u00b2", "rad/s", "rad")[integrations]
    if signal.startswith("accel"):
        return ("m/s\u00b2", "m/s", "m")[integrations]
    return "N" if signal.startswith("force") else "N m"


def _resolve(items, model, sys_, which: str) -> list[int]:
    """CLI channels (1-based numbers, labels, signal names) -> 0-based indices of ``sys_``."""
    names = list(sys_.input_labels if which == "inputs" else sys_.output_labels)
    out = []
    for item in items:
        if isinstance(item, int):
            if not 1 <= item <= len(names):
                raise _UsageError(f"--{which}: channel {item} out of range 1..{len(names)} (see 'satdyn model')")
            out.append(item - 1)
        elif item in model.channels:
            out.append(model.channels.index(item))
        elif item in names:
            out.append(names.index(item))
        else:
            raise _UsageError(f"--{which}: unknown channel {item!r}; the channels are "
                              + ", ".join(f"{k + 1} {c!r}" for k, c in enumerate(model.channels)))
    return out


def _sigma_structured(args, model, plt) -> int:
    """Singular values of a model too large for a state matrix, from its structured form."""
    from . import analysis

    if args.inputs or args.outputs or args.channels:
        print("satdyn: error: --inputs/--outputs/--channels need the dense model, which is too large here; "
              "plot every channel or use the Python API (Model.frequency_response)", file=sys.stderr)
        return 1
    data = model.frequency_response(model.default_omega(), args.model)
    source = f"{model.name} ({args.model} model at {model.point_label}, {model.structure.n_states:,} states)"
    fig = analysis.sigma_plot(data, title=args.title or f"Singular values: {source}")
    fig.savefig(args.output, dpi=120, bbox_inches="tight")
    plt.close(fig)
    print(f"wrote {args.output}")
    return 0


def _sigma_samples(args, model, plt) -> int:
    """Figure 3.8: singular values of sampled parameter values, from the batched builds."""
    from . import analysis
    from .uncertain import uncertain_model
    from .uncertain.analysis import sigma_envelope

    problem = ("--samples draws singular values: use it with --sigma" if args.kind != "sigma" else
               f"--samples needs uncertain parameters; {args.file} has none" if not model.spacecraft.uncertain
               else "--samples must be a positive number" if args.samples < 1 else
               "--samples plots every channel: --inputs/--outputs/--channels do not apply"
               if args.inputs or args.outputs or args.channels else None)
    if problem:
        print(f"satdyn: error: {problem}", file=sys.stderr)
        return 1
    um = uncertain_model(model.spacecraft, at=_point(args.at))
    env = sigma_envelope(um, n=args.samples, seed=args.seed, omega=model.default_omega(1500), model=args.model)
    source = f"{model.name} ({args.model} model at {model.point_label}, {args.samples} samples)"
    fig = analysis.sigma_envelope_plot(env, which="all", title=args.title or f"Singular values: {source}")
    fig.savefig(args.output, dpi=120, bbox_inches="tight")
    plt.close(fig)
    print(f"wrote {args.output}")
    return 0


def _plot(args, model) -> int:
    import control
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from . import analysis

    from .model import MAX_DENSE_STATES

    if args.samples is not None:
        return _sigma_samples(args, model, plt)
    if args.kind == "sigma" and model.structure.n_states > MAX_DENSE_STATES and not args.minreal:
        return _sigma_structured(args, model, plt)
    sys_ = model.inverse_model(minimal=args.minreal) if args.model == "inverse" \
        else model.direct_model(minimal=args.minreal)
    everything = list(range(1, len(model.channels) + 1))
    time_plot = args.kind in ("impulse", "step")
    try:
        chosen_in = args.inputs or args.channels or ([1] if time_plot else everything)
        chosen_out = args.outputs or args.channels or everything
        ins = _resolve(chosen_in, model, sys_, "inputs")
        outs = _resolve(chosen_out, model, sys_, "outputs")
    except _UsageError as err:
        print(f"satdyn: error: {err}", file=sys.stderr)
        return 1
    integrations = (args.integrate if args.integrate is not None else (2 if args.model == "inverse" else 0)) \
        if time_plot else 0
    if integrations and args.model == "direct":
        print("satdyn: error: --integrate applies to the outputs of the inverse model (accelerations)",
              file=sys.stderr)
        return 1
    in_names, out_names = list(sys_.input_labels), list(sys_.output_labels)
    sub = sys_[outs, ins]
    for _ in range(integrations):
        n = sub.noutputs
        sub = control.ss(np.zeros((n, n)), np.eye(n), np.eye(n), np.zeros((n, n))) * sub
    in_labels = [f"{model.channels[i]} ({_unit(in_names[i])})" for i in ins]
    out_labels = [f"{model.channels[o]} ({_unit(out_names[o], integrations)})" for o in outs]
    source = f"{model.name} ({args.model} model at {model.point_label})"
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        if args.kind == "sigma":
            fig = analysis.sigma_plot(sub, title=args.title or f"Singular values: {source}")
        elif args.kind == "bode":
            pairs = "diagonal" if len(ins) == len(outs) and (args.inputs is None and args.outputs is None) else "all"
            fig = analysis.bode_plot(sub, pairs=pairs, input_labels=in_labels, output_labels=out_labels,
                                     title=args.title or f"Bode diagram: {source}")
        else:
            unit_in = "impulse" if args.kind == "impulse" else "step"
            plot = analysis.impulse_plot if args.kind == "impulse" else analysis.step_plot
            title = args.title or (f"{unit_in.capitalize()} response: {source}"
                                   + (", outputs integrated twice" if integrations == 2 else
                                      ", outputs integrated once" if integrations == 1 else ""))
            amount = [(f"1 {_unit(in_names[i])} s impulse" if args.kind == "impulse" else
                       f"1 {_unit(in_names[i])} step") + f" on {model.channels[i]}" for i in ins] \
                if args.model == "inverse" else [f"unit {unit_in} on {lab}" for lab in in_labels]
            fig = plot(sub, args.tfinal, input_labels=amount,
                       output_labels=out_labels, title=title)
    for w in caught:
        print(f"satdyn: warning: {w.message}", file=sys.stderr)
    try:
        fig.savefig(args.output, dpi=120)
    except ValueError as err:
        print(f"satdyn: error: cannot write {args.output}: {err}", file=sys.stderr)
        return 1
    finally:
        plt.close(fig)
    print(f"wrote {args.output}")
    return 0


def _demo(args) -> int:
    import matplotlib

    matplotlib.use("Agg")
    from .sessions import SESSIONS, run_all

    names = args.only or SESSIONS
    unknown = [n for n in names if n not in SESSIONS]
    if unknown:
        print(f"satdyn: error: unknown session {unknown[0]!r}; the sessions are {', '.join(SESSIONS)}",
              file=sys.stderr)
        return 1
    status, figures, skipped = 0, [], []
    for name in names:
        try:
            (result,) = run_all(args.output, args.examples, names=[name])
        except FileNotFoundError as err:
            print(f"satdyn: error: {err}", file=sys.stderr)
            return 1
        except SatdynError as err:
            if args.debug:
                raise
            print(f"satdyn: error: session {name}: {err}", file=sys.stderr)
            status = 1
            continue
        print(result.text)
        print()
        figures += result.figures
        if result.skipped:
            skipped.append(f"{name} ({result.skipped})")
    print(f"{len(figures)} figure{'s' if len(figures) != 1 else ''} written to {args.output}")
    if skipped:
        print("skipped: " + "; ".join(skipped))
    return status


def _vec(v, scale: float | None = None) -> str:
    """Numbers to 6 digits; round-off below 1e-12 of ``scale`` shows as 0."""
    v = np.asarray(v, dtype=float).ravel()
    tiny = 1e-12 * (scale if scale is not None else max(np.abs(v).max(initial=0.0), 1e-300))
    return "[" + ", ".join(f"{(0.0 if abs(x) < tiny else x):.6g}" for x in v) + "]"


def _matrix(m: np.ndarray) -> str:
    tiny = 1e-12 * max(np.abs(m).max(initial=0.0), 1e-300)
    m = np.where(np.abs(m) < tiny, 0.0, m)
    width = max(len(f"{v:.4g}") for v in m.ravel()) + 2
    return "\n".join("".join(f"{v:>{width}.4g}" for v in row) for row in m)


#: ``satdyn model`` lists the modes of models up to this size (a dense eigenvalue problem) ...
SUMMARY_MAX_STATES = 2_000
#: ... and prints at most this many eigenvalues of each model.
SUMMARY_MAX_ROWS = 60


def _uncertain_lines(spacecraft) -> list[str]:
    params = _parameters(spacecraft)
    out = [f"Uncertain parameters ({len(params)}): the model below is at their nominal values"]
    width = max(len(p.name) for p in params)
    ranges = [f"[{p.low:.6g}, {p.high:.6g}]" for p in params]
    span = max(len(r) for r in ranges)
    for p, r in zip(params, ranges):
        out.append(f"  {p.name:<{width}}  {p.nominal:>10.6g}  {r:<{span}}  " + ", ".join(p.paths))
    out.append("  sample them with 'satdyn sample FILE -n N -o out.npz'; LFTs: 'satdyn export FILE --lft -o out.mat'")
    out.append("")
    return out


def render_summary(model, source: str, minimal: bool = False) -> str:
    """The text of ``satdyn model``."""
    from .analysis.modes import ModesTable, modes_table

    s = model.structure
    dense = s.n_states <= SUMMARY_MAX_STATES
    out = [f"{model.name}  ({source})", ""]
    out.append(f"  total mass          {model.total_mass:.6g} kg")
    length = max(np.abs(model.tree.anchor).max(initial=0.0), np.abs(model.tree.cg).max(initial=0.0), 1.0)
    out.append(f"  centre of mass G    {_vec(model.total_cg, length)} m   (hub frame, from O)")
    out.append("  inertia at G        " + "\n                      ".join(
        _vec(row, np.abs(model.inertia_at_cg).max()) for row in model.inertia_at_cg) + "   kg m^2")
    out.append(f"  model written at    {model.point_label} = {_vec(model.reference_point, length)} m")
    out.append("")
    if model.spacecraft.uncertain:
        out += _uncertain_lines(model.spacecraft)
    out.append(f"Channels ({len(model.channels)}): inputs accelerations, outputs forces (direct model)")
    out += [f"  {i + 1:3d}  {label}" for i, label in enumerate(model.channels)]
    out.append("")
    kind = "minimal realisation" if minimal else "realisation"
    tops = len(model.tree.spinner_body)
    composition = f"{len(s.omega)} cantilevered modes, {tops} spinning top{'s' if tops != 1 else ''}"
    if tops:
        composition += f", {2 * len(s.gyro_momentum)} gyroscopic integrators (rank of G)"
    if not dense:
        out.append(f"Direct and inverse models: {s.n_states:,} states ({composition}; cantilevered modes "
                   f"from {s.omega.min():.3g} to {s.omega.max():.3g} rad/s)" if len(s.omega) else
                   f"Direct and inverse models: {s.n_states:,} states ({composition})")
        out.append(f"  modes not listed above {SUMMARY_MAX_STATES:,} states: use 'satdyn plot FILE --sigma', "
                   "or Model.frequency_response and Model.structure in Python")
        return "\n".join(out).rstrip() + "\n"
    direct = model.direct_model(minimal=minimal)
    inverse = model.inverse_model(minimal=minimal)
    for title, sys_ in (("Direct model", direct), ("Inverse model", inverse)):
        out.append(f"{title}: {sys_.nstates} states ({kind}; {composition})")
        if sys_.nstates:
            table = modes_table(sys_)
            shown = table if len(table) <= SUMMARY_MAX_ROWS else ModesTable(table[:SUMMARY_MAX_ROWS])
            out += ["  " + line for line in str(shown).splitlines()]
            if len(shown) < len(table):
                out.append(f"  ... {len(table) - len(shown)} more eigenvalues ('satdyn export' writes the matrices)")
        else:
            out.append("  static gain (rows: outputs, columns: inputs, in channel order):")
            out += ["  " + line for line in _matrix(np.asarray(sys_.D)).splitlines()]
        out.append("")
    return "\n".join(out).rstrip() + "\n"


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
