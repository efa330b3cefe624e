"""Bounded-time fuzzing: whatever the input, only satdyn's own errors come out.

Two readers take untrusted text: the MATLAB-subset interpreter and the YAML
loader. Here every builtin is called with hostile arguments (NaN, Inf, huge,
negative, empty, text, cells, structs, uncertain values), and YAML documents are
generated and mutated from the examples; the only outcomes allowed are a result
or a :class:`~satdyn.errors.SatdynError` whose message is not the interpreter's
"internal error". The number of examples is bounded (``SATDYN_FUZZ_EXAMPLES``
raises it for a long run); the whole file runs in about 20 s.
"""

from __future__ import annotations

import os

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import satdyn
from satdyn.description.loading import loads
from satdyn.errors import SatdynError
from satdyn.legacy.mlang import Limits, run_source
from satdyn.legacy.mlang.builtins import BUILTINS

SCALE = int(os.environ.get("SATDYN_FUZZ_EXAMPLES", "0")) or 1
FUZZ = settings(max_examples=150 * SCALE, deadline=None, suppress_health_check=list(HealthCheck))
LIMITS = Limits(max_elements=20_000, max_work=300_000, max_statements=2_000, max_operations=20_000,
                max_string_length=5_000, max_output=20_000)

HOSTILE = ["NaN", "Inf", "-Inf", "1e20", "-1e20", "1e308", "-1", "0", "0.5", "2", "3e9", "1e19", "[]",
           "[NaN 1; 2 3]", "[1 2 3]", "[1; 2; 3]", "eye(3)", "zeros(0, 3)", "'%*d'", "'%s'", "'%.*f'", "''",
           "'abc'", "{1, 'a'}", "cell(1, 3)", "struct('a', 1)", "true", "[true false]", "ureal('p', 1)",
           "ones(100)", "1:1000", "-0", "1e-320", "pi"]
NAMES = sorted(set(BUILTINS) - {"ureal"}) + ["ureal"]


def _only_ours(run, *args, **kwargs) -> None:
    try:
        run(*args, **kwargs)
    except SatdynError as err:
        assert "internal error" not in str(err), str(err)


@FUZZ
@given(st.sampled_from(NAMES), st.lists(st.sampled_from(HOSTILE), max_size=4))
def test_every_builtin_with_hostile_arguments(name, args):
    _only_ours(run_source, f"x = {name}({', '.join(args)});", "fuzz.m", LIMITS)


@FUZZ
@given(st.sampled_from(HOSTILE), st.sampled_from(HOSTILE), st.sampled_from(
    ["x(a)", "x(a, b)", "x(a) = b", "x(a, b) = 1", "x{a}", "x{a} = b", "x(:)", "x(end + a)", "x(a:b)",
     "x = a * b", "x = a \\ b", "x = a ^ b", "x = [a, b]", "x = [a; b]", "x = a:b", "x.(a)",
     "for k = a, x = b; end", "if a, x = b; end", "x = sprintf(a, b)", "x = num2str(a, b)"]))
def test_indexing_and_operators_with_hostile_values(a, b, template):
    _only_ours(run_source, f"x = ones(3); a = {a}; b = {b};\n{template};", "fuzz.m", LIMITS)


_SCALARS = st.one_of(
    st.none(), st.booleans(), st.integers(-10**40, 10**40), st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=8), st.sampled_from(["yes", "no", "on", "012", "1:30", "0x1f", ".inf", "2020-01-01",
                                          "!!set {a}", "*a", "&a", "!!python/name:os.system", "\x1b[2J"]))
_KEYS = st.sampled_from(["name", "hub", "mass", "cg", "inertia", "xx", "yy", "zz", "xy", "appendages", "anchor",
                         "body", "type", "rigid", "flexible", "spinner", "assembly", "file", "modes",
                         "participation", "frequencies", "damping", "joint", "revolute", "axis", "angle",
                         "uncertain", "nominal", "percentage", "range", "plusminus", "hub.mass", "spin_rate",
                         "spin_inertia", "radial_inertia", "orientation", "dcm", "reference"])
_DATA = st.recursive(_SCALARS, lambda inner: st.one_of(st.lists(inner, max_size=4),
                                                       st.dictionaries(_KEYS, inner, max_size=5)), max_leaves=25)


@FUZZ
@given(st.dictionaries(_KEYS, _DATA, max_size=5))
def test_generated_descriptions(data):
    text = yaml.safe_dump(data, allow_unicode=True)
    _only_ours(loads, text, source="fuzz.yaml", base_dir=satdyn.EXAMPLES)


_EXAMPLES = [p.read_text(encoding="utf-8") for p in sorted(satdyn.EXAMPLES.glob("*.yaml"))]
_INSERTS = ["yes", "no", "- ", ": ", "[", "]", "{", "}", "&a ", "*a", "!!set ", "!!python/object:x ", "\n  ",
            "1e400", "-", "0x", "1:2", "'", '"', "\t", "<<: *a\n", "? [1, 2]\n", "nan", ".inf", "\x00", "\x1b"]


@FUZZ
@given(st.sampled_from(range(len(_EXAMPLES))),
       st.lists(st.tuples(st.floats(0, 1), st.sampled_from(_INSERTS), st.integers(0, 6)), min_size=1, max_size=4))
def test_mutated_examples(index, edits):
    text = _EXAMPLES[index]
    for where, insert, cut in edits:
        k = int(where * len(text))
        text = text[:k] + insert + text[k + cut:]
    _only_ours(loads, text, source="fuzz.yaml", base_dir=satdyn.EXAMPLES)
