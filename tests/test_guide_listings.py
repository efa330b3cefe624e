"""Each session prints the guide's listing (tests/guide_listings.py), number by number, at the printed digits."""

from __future__ import annotations

import re

import matplotlib
import pytest

matplotlib.use("Agg")

from guide_listings import LISTINGS, RUN_ARGS  # noqa: E402

from satdyn.sessions import SESSIONS  # noqa: E402

#: A number, not the digits of a name (``y12``, ``u3``, ``CMG #1``).
NUMBER = re.compile(r"(?<![\w.#])[-+]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")
#: What a modes table writes after a mode at exactly 0 ("rigid-body mode at 0"): words, not numbers.
MODE_AT_ZERO = re.compile(r"\s+(?:[a-z-]+ mode|integrator) at 0$")
#: Round-off, as the guide's 1e-15 real parts of undamped eigenvalues.
ROUND_OFF = 1e-9


def output_numbers(text: str, anchor: str) -> list[str]:
    """The numbers printed by the statement that starts with ``anchor`` (up to the next statement)."""
    lines = text.splitlines()
    starts = [k for k, line in enumerate(lines) if line.startswith(">>> " + anchor)]
    assert len(starts) == 1, f"the statement {anchor!r} appears {len(starts)} times in the transcript"
    out = []
    for line in lines[starts[0] + 1:]:
        if line.startswith(">>> "):
            break
        if line.startswith("... ") or line.startswith("[figure") or line.startswith("% "):
            continue
        line = re.sub(r"(\d) ([+-]) (\d)", r"\1 \2\3", line)    # "-3.0e+01 + 3.8e+01i" -> two numbers
        line = MODE_AT_ZERO.sub("", line)
        out += NUMBER.findall(line)
    return out


def _format_like(printed: str, value: float) -> str:
    """``value`` written with the digits of ``printed`` (fixed decimals or a mantissa and exponent)."""
    m = re.fullmatch(r"[-+]?\d+(?:\.(\d+))?([eE][-+]?\d+)?", printed)
    assert m, printed
    decimals = len(m.group(1) or "")
    text = f"{value:.{decimals}e}" if m.group(2) else f"{value:.{decimals}f}"
    return text


def agrees(guide: str, ours: str) -> bool:
    """Whether satdyn's printed number ``ours`` is the guide's ``guide`` (with its marks) at the printed digits."""
    if guide.startswith("~"):
        return abs(float(ours)) < ROUND_OFF
    if ">" in guide:
        guide = guide.split(">", 1)[1]
    value = float(ours)
    if guide.startswith("±"):
        guide, value = guide[1:].lstrip("-"), abs(value)
    return float(_format_like(guide, value)) == float(_format_like(guide, float(guide)))


def compare(text: str, listing) -> list[str]:
    """Every difference between a transcript and the guide's listing, one line each."""
    problems = []
    for anchor, numbers in listing:
        expected = numbers.split()
        got = output_numbers(text, anchor)
        if len(got) != len(expected):
            problems.append(f"{anchor}: {len(got)} numbers printed, the guide prints {len(expected)}: {got}")
            continue
        for k, (g, o) in enumerate(zip(expected, got)):
            if not agrees(g, o):
                problems.append(f"{anchor}: number {k + 1}: satdyn prints {o}, the guide {g}")
    return problems




@pytest.mark.parametrize("name", sorted(LISTINGS))
def test_the_session_prints_the_guides_listing(name):
    import importlib

    assert name in SESSIONS
    session = importlib.import_module(f"satdyn.sessions.{name}")
    result = session.run(**RUN_ARGS.get(name, {}))
    assert result.skipped is None
    problems = compare(result.text, LISTINGS[name])
    assert not problems, "\n".join(problems)


def test_the_comparison_fails_when_a_number_moves():
    text = "\n".join([">>> print(modes_table(bf2))", "     -3.00e+01 + 3.81e+01i   6.18e-01   4.85e+01",
                      ">>> Md, removed = minreal(model.direct_model())", "2 states removed.",
                      ">>> M3x3, removed = minreal(Md[0:3, 0:3])", "6 states removed.", "Rot. X  5.315  0",
                      ">>> Mi", "     1.07e-14 + 4.83e+01i  -2.83e-16   4.83e+01"])
    listing = [("print(modes_table(bf2))", "-3.00e+01 3.81e+01 6.18e-01 4.85e+01"),
               ("Md, removed = minreal(", "2"), ("M3x3", "6 5.315 0"), ("Mi", "~1e-15 4.83e+01 ~2e-16 4.83e+01")]
    assert compare(text, listing) == []
    for old, new in (("3.81e+01i", "3.82e+01i"), ("2 states", "3 states"), ("5.315", "5.316"),
                     ("   4.85e+01", "   4.86e+01"), ("+ 3.81", "- 3.81"), ("1.07e-14", "1.07e-04")):
        assert compare(text.replace(old, new, 1), listing), (old, new)
    assert compare(text, [("Md, removed = minreal(", "2>3")])       # a documented difference is checked too
    assert compare(text, [("M3x3", "6 5.315")])                     # one number more than the guide prints
    assert agrees("±0.0120", "-0.0120") and not agrees("±0.0120", "-0.0121")
    table = ">>> Md = model.direct_model()\n        u1    u12\ny1    1400  523.7\ny12  -5.646e-17  2464"
    assert output_numbers(table, "Md =") == ["1400", "523.7", "-5.646e-17", "2464"]   # not the labels' digits
    assert agrees("0.0120", "0.01199") and not agrees("0.0120", "0.01194")
    zeros = ">>> print(modes_table(Md))\n      0          -          0  integrator at 0\n" \
            "      0          -          0  rigid-body mode at 0"
    assert output_numbers(zeros, "print(modes_table(Md))") == ["0", "0", "0", "0"]   # the notes' words
