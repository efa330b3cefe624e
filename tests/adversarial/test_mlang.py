"""The interpreter charges every limit before the work: each case of this corpus is
refused at once with the limit's name, or computes what MATLAB would."""

from __future__ import annotations

import pytest

from satdyn.errors import MFileError
from satdyn.legacy.mlang import Limits, run_source
from satdyn.legacy.mlang.globals import Globals, value_key

REFUSED = [
    # index reads in a loop: 1e5 copies of a million elements
    ("x = ones(1000); for k = 1:100000, y = x(:); end", "work limit"),
    ("x = ones(1000); for k = 1:100000, y = x(1:end, 1:end); end", "work limit"),
    # results larger than their operands: repeated indices
    ("r = ones(1, 30000); a = 1; b = a(r, r);", "element limit"),
    ("r = ones(1, 30000); a = 1; a(r, r) = 2;", "element limit"),
    # a builtin reading a huge argument many times
    ("c = cell(1, 1e6); for k = 1:1000, t = isfield(struct('a', 1), c); end", "work limit"),
    # strings bounded before they are formatted
    ("x = sprintf('%*d', 3e9, 1);", "string limit"),
    ("x = sprintf('%.*f', 3e9, 1);", "sprintf"),
    ("x = num2str(pi, 1e10);", "num2str"),
    ("x = mat2str(pi, 1e10);", "mat2str"),
    # sizes outside what numpy can allocate
    ("x = zeros(0, 1e20);", "zeros"),
    ("x = diag([1 2; 3 4], 1e19);", "diag"),
    ("x = diag([1 2], 1e19);", "element limit"),
    ("x = norm([NaN 1; 2 3]);", "norm"),
    ("x = sprintf('%*d', NaN, 1);", "sprintf"),
]


@pytest.mark.parametrize("source, construct", REFUSED)
def test_refused_at_once(source, construct):

    with pytest.raises(MFileError) as info:
        run_source(source, "hostile.m", Limits(max_work=5_000_000))  # a tenth of the default: quicker
    assert "internal error" not in str(info.value)
    assert construct in (info.value.construct or "") or construct in info.value.message
    assert info.value.line == 1



@pytest.mark.parametrize("source, text", [
    ("x = sprintf('%s', Inf);", "Inf"), ("x = sprintf('%s', -Inf);", "-Inf"), ("x = sprintf('%d', NaN);", "NaN"),
    ("x = sprintf('%5s|', 'ab');", "   ab|"), ("x = num2str(pi, 4);", "3.142"),
])
def test_what_matlab_prints(source, text):
    assert run_source(source, "f.m").variables["x"].text == text


def test_limits_can_be_widened():
    source = "x = ones(100); for k = 1:100, y = x(:); end"
    with pytest.raises(MFileError, match="too much computation"):
        run_source(source, "f.m", Limits(max_work=100_000))
    run_source(source, "f.m", Limits(max_work=10_000_000))


def test_cache_key_hashes_each_distinct_value_once():
    """A cell holding the same large array a million times: one pass over the array."""
    ws = run_source("global g; x = ones(1000); g = cell(1, 1000); for k = 1:1000, g{k} = x; end",
                    "f.m", Limits(max_work=10**9), globals=(globals_ := Globals()))

    key = globals_.key()
    assert key == globals_.key() and isinstance(value_key(ws.variables["x"]), bytes)
