"""Interpreter: MATLAB semantics of values, operators, indexing and assignment."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

from satdyn.errors import MFileError
from satdyn.legacy.mlang import Cell, Char, Struct, run_source


def var(source: str, name: str = "x"):
    return run_source(source, "t.m").variables[name]


def num(source: str, name: str = "x") -> np.ndarray:
    value = var(source, name)
    assert isinstance(value, np.ndarray)
    return value


@pytest.mark.parametrize(
    "expr, expected",
    [
        ("-2^2", -4.0),
        ("2^-1", 0.5),
        ("2^3^2", 64.0),  # left to right
        ("1+2*3", 7.0),
        ("(1+2)*3", 9.0),
        ("2*-3", -6.0),
        ("-3+5", 2.0),
        ("10/2/5", 1.0),
        ("2\\10", 5.0),
        ("1 - - 1", 2.0),
        ("~0 + 1", 2.0),
        ("1 < 2 == 1", 1.0),
        ("1 + 2 > 2", 1.0),
        ("3 > 2 & 0 | 1", 1.0),
        ("0 && undefined_name", 0.0),  # short-circuit: the right side is not evaluated
        ("1 || undefined_name", 1.0),
        ("1.0e+03*0.0086", 8.6),
        ("pi", np.pi),
        ("cosd(90)", 0.0),
        ("sind(30)", 0.5),
        ("deg2rad(180)", np.pi),
        ("rad2deg(pi/2)", 90.0),
        ("atan2(1, 1)", np.pi / 4),
        ("sqrt(16) + abs(-2) + exp(0) + log(1)", 7.0),
        ("mod(-1, 3) + rem(-1, 3)", 1.0),
        ("round(2.5) + round(-2.5)", 0.0),
        ("norm([3 4])", 5.0),
        ("trace(eye(3))", 3.0),
        ("det([2 0; 0 3])", 6.0),
        ("numel(zeros(2, 3)) + length(ones(4, 2)) + isempty([])", 11.0),
    ],
)
def test_scalar_expressions(expr, expected):
    (value,) = num(f"x = {expr};").ravel()
    assert_allclose(value, expected, rtol=1e-12, atol=1e-15)


def test_numbers_are_2d_arrays():
    assert num("x = 5;").shape == (1, 1)
    assert num("x = [1 2 3];").shape == (1, 3)
    assert num("x = [1; 2; 3];").shape == (3, 1)
    assert num("x = [];").shape == (0, 0)


def test_matrix_product_and_element_wise_product():
    a = np.array([[1.0, 2.0], [3.0, 4.0]])
    assert_allclose(num("a = [1 2; 3 4]; x = a*a;"), a @ a)
    assert_allclose(num("a = [1 2; 3 4]; x = a.*a;"), a * a)
    assert_allclose(num("a = [1 2; 3 4]; x = a^3;"), a @ a @ a)
    assert_allclose(num("a = [1 2; 3 4]; x = a^-1;"), np.linalg.inv(a), rtol=1e-12)
    assert_allclose(num("a = [1 2; 3 4]; x = a\\[5; 6];"), np.linalg.solve(a, [[5], [6]]))
    assert_allclose(num("a = [1 2; 3 4]; x = [5 6]/a;"), np.array([[5, 6]]) @ np.linalg.inv(a))
    assert_allclose(num("x = [1 2 3] + [10; 20];"), [[11, 12, 13], [21, 22, 23]])  # expansion


def test_antisym_squared_as_in_the_tutorial():
    # antisym(v)^2 = v v' - (v'v) I, checked by the identity rather than the same formula
    v = np.array([0.0063, -0.0200, 1.7744])
    x = num("v = [0.0063; -0.0200; 1.7744]; x = antisym(v)^2;")
    assert_allclose(x, np.outer(v, v) - v @ v * np.eye(3), rtol=1e-12, atol=1e-15)
    assert_allclose(num("x = antisym([1 2 3])*[4; 5; 6];").ravel(), np.cross([1, 2, 3], [4, 5, 6]))


def test_transposes():
    assert_array_equal(num("a = [1 2 3]; x = a';"), [[1], [2], [3]])
    assert_array_equal(num("a = [1 2; 3 4]; x = a.';"), [[1, 3], [2, 4]])
    assert_array_equal(num("a = [1 2 3]; b = [4 5 6]; x = [a' b'];"), [[1, 4], [2, 5], [3, 6]])
    assert_array_equal(num("a = [1 2]; x = -a';"), [[-1], [-2]])


@pytest.mark.parametrize(
    "expr, expected",
    [
        ("1:3", [1, 2, 3]),
        ("0:0.5:2", [0, 0.5, 1, 1.5, 2]),
        ("3:-1:1", [3, 2, 1]),
        ("3:1", []),
        ("1:0:5", []),
        ("1:2:6", [1, 3, 5]),
    ],
)
def test_ranges(expr, expected):
    x = num(f"x = {expr};")
    assert x.shape == (1, len(expected))
    assert_allclose(x.ravel(), expected)


def test_range_reaches_its_end_exactly():
    x = num("x = 0:0.1:1;")
    assert x.shape == (1, 11) and x[0, -1] == 1.0


def test_indexing():
    assert_array_equal(num("a = [1 2 3; 4 5 6]; x = a(2, 3);"), [[6]])
    assert_array_equal(num("a = [1 2 3; 4 5 6]; x = a(4);"), [[5]])  # column-major
    assert_array_equal(num("a = [1 2 3; 4 5 6]; x = a(:, 2);"), [[2], [5]])
    assert_array_equal(num("a = [1 2 3; 4 5 6]; x = a(:);"), [[1], [4], [2], [5], [3], [6]])
    assert_array_equal(num("a = [1 2 3; 4 5 6]; x = a(end, end-1);"), [[5]])
    assert_array_equal(num("a = [5 6 7]; x = a([3 1]);"), [[7, 5]])
    assert_array_equal(num("a = [5; 6; 7]; x = a([3 1]);"), [[7], [5]])  # orientation of a
    assert_array_equal(num("a = [5 6 7]; x = a(a > 5);"), [[6, 7]])  # logical index
    assert_array_equal(num("a = [1 2; 3 4]; x = a(end);"), [[4]])
    assert_array_equal(num("a = [1 2; 3 4]; x = a(min(end, 7));"), [[4]])


def test_struct_and_cell_autovivification():
    ws = run_source("MB.Name = 'Platform'; SA{2}.P = [0;1;0]; SA{2}.P(3) = 2;", "t.m")
    mb, sa = ws.variables["MB"], ws.variables["SA"]
    assert isinstance(mb, Struct) and mb.fields["Name"].text == "Platform"
    assert isinstance(sa, Cell) and sa.items.shape == (1, 2)
    assert sa.element(0).shape == (0, 0)  # the gap is []
    assert_array_equal(sa.element(1).fields["P"], [[0], [1], [2]])


def test_nested_autovivification_with_an_index_variable():
    ws = run_source("i = 3; SA{i}.P(3) = 2; c{2, 3} = 'x';", "t.m")
    sa = ws.variables["SA"]
    assert sa.items.shape == (1, 3)
    assert_array_equal(sa.element(2).fields["P"], [[0, 0, 2]])  # grown as a row
    assert ws.variables["c"].items.shape == (2, 3)


def test_growing_arrays():
    assert_array_equal(num("x(2, 3) = 1;"), [[0, 0, 0], [0, 0, 1]])
    assert_array_equal(num("x = [1 2]; x(4) = 5;"), [[1, 2, 0, 5]])
    assert_array_equal(num("x = [1; 2]; x(3) = 5;"), [[1], [2], [5]])
    assert_array_equal(num("x = eye(2); x(3, :) = [7 8];"), [[1, 0], [0, 1], [7, 8]])
    assert_array_equal(num("x(:, 1) = [1; 2; 3];"), [[1], [2], [3]])
    assert_array_equal(num("x = zeros(2); x(:) = 1:4;"), [[1, 3], [2, 4]])
    assert_array_equal(num("x = [1 2 3]; x(end+1) = 4;"), [[1, 2, 3, 4]])
    with pytest.raises(MFileError, match=r"t\.m:1:15: x\(5\) = \.\.\.: a 2x2 matrix cannot grow"):
        run_source("x = eye(2);   x(5) = 1;", "t.m")


def test_values_are_copied_on_assignment():
    ws = run_source("a.x = 1; b = a; b.x = 2; c = [1 2]; d = c; d(1) = 9;", "t.m")
    assert ws.variables["a"].fields["x"][0, 0] == 1
    assert ws.variables["c"][0, 0] == 1


def test_strings():
    assert var("x = 'it''s';").text == "it's"
    assert var('x = "double";').text == "double"
    assert var("x = ['CMG #' num2str(3)];").text == "CMG #3"
    assert var("x = [num2str(pi) ' ' num2str(0.5) ' ' int2str(2.7)];").text == "3.1416 0.5 3"
    assert var("x = 'abc'; x = x(end:-1:1);").text == "cba"
    assert num("x = 'a' + 1;")[0, 0] == 98
    assert var("x = '';").codes.shape == (0, 0)


def test_cells_and_structs():
    ws = run_source("c = {1, 'two'; [3 4], {5}}; a = c{2, 1}; b = c{1, 2}; "
                    "s = struct('m', 5, 'Name', 'x'); n = numel(c); f = isfield(s, 'm');", "t.m")
    v = ws.variables
    assert_array_equal(v["a"], [[3, 4]])
    assert v["b"].text == "two"
    assert v["s"].fields["m"][0, 0] == 5
    assert v["n"][0, 0] == 4 and v["f"][0, 0]


def test_builtins():
    assert_array_equal(num("x = size(zeros(2, 3));"), [[2, 3]])
    ws = run_source("[m, n] = size(ones(4, 5)); [~, k] = max([3 9 2]);", "t.m")
    assert ws.variables["m"][0, 0] == 4 and ws.variables["n"][0, 0] == 5
    assert ws.variables["k"][0, 0] == 2
    assert_array_equal(num("x = diag([1 2]);"), [[1, 0], [0, 2]])
    assert_array_equal(num("x = diag([1 2; 3 4]);"), [[1], [4]])
    assert_allclose(num("x = inv([2 0; 0 4]);"), [[0.5, 0], [0, 0.25]])
    assert_array_equal(num("x = eye(2, 3);"), [[1, 0, 0], [0, 1, 0]])
    assert_array_equal(num("x = zeros([1 2]) + ones(1, 2);"), [[1, 1]])
    assert_array_equal(num("x = cross([1 0 0], [0 1 0]);"), [[0, 0, 1]])
    assert_array_equal(num("x = sum([1 2; 3 4]);"), [[4, 6]])
    assert_array_equal(num("x = reshape(1:6, 2, 3);"), [[1, 3, 5], [2, 4, 6]])


def test_assignment_positions_are_recorded():
    ws = run_source("MB.I = eye(3);\nMB.I(1,2) = 5;\nSA{1}.m = 1;\ns.m = 2;\nSA{1} = s;\n"
                    "SA{2}.m = 3;", "t.m")
    assert (ws.position(("MB", "I")).line, ws.position(("MB", "I", "x")).line) == (2, 2)
    assert ws.position(("SA", 1, "m")).line == 5  # SA{1} = s replaced SA{1}.m
    assert ws.position(("SA", 2, "m")).line == 6
    assert ws.first_position(("SA",)).line == 5
    assert ws.position(("nothing",)) is None


@pytest.mark.parametrize(
    "source, message",
    [
        ("x = cso(1);", r"t\.m:1:5: undefined function or variable 'cso'; did you mean 'cos'\?"),
        ("mass = 1; y = mas + 1;", r"t\.m:1:15: undefined function or variable 'mas'; did you mean 'mass'\?"),
        ("MB.m = 1; y = MB.mass;", r"t\.m:1:15: MB has no field 'mass'; did you mean 'm'\?"),
        ("x = [1 2 3]; y = x(4);", r"t\.m:1:18: index 4 is out of range: the array has 3 elements"),
        ("x = eye(2); y = x(3, 1);", r"t\.m:1:17: row index 3 is out of range: the array is 2x2"),
        ("x = [1 2 3]; y = x(0);", r"t\.m:1:18: an index must be a positive integer; got 0"),
        ("x = [1 2 3]; y = x(1.5);", r"t\.m:1:18: an index must be a positive integer; got 1\.5"),
        ("y = [1 2] * [3 4];", r"t\.m:1:11: operator '\*': inner dimensions do not agree \(1x2 times 1x2\)"),
        ("y = [1 2] + [1 2 3];", r"t\.m:1:11: operator '\+': sizes 1x2 and 1x3 do not agree"),
        ("y = [1 2; 3];", r"t\.m:1:5: \[\.\.\.\]: dimensions are not consistent"),
        ("y = [1 2]^2;", r"t\.m:1:10: operator '\^' is the matrix power"),
        ("y = sqrt(-1);", r"t\.m:1:5: sqrt\(\) of a negative number is complex"),
        ("y = (-8)^(1/3);", r"t\.m:1:9: operator '\^': a negative number to a non-integer power is complex"),
        ("y = zeros(1, 2, 3);", r"t\.m:1:5: zeros\(\): arrays of more than 2 dimensions"),
        ("y = antisym([1 2]);", r"t\.m:1:5: antisym\(\): the argument must have 3 components"),
        ("y = cos(1, 2);", r"t\.m:1:5: cos\(\) takes 1 argument; got 2"),
        ("y = inv([1 2; 2 4]);", r"t\.m:1:5: inv\(\): the matrix is singular"),
        ("x = 5; x.a = 1;", r"t\.m:1:8: cannot set field 'a': x is a double, not a struct"),
        ("x = 5; y = x{1};", r"t\.m:1:12: brace indexing '\{\}' needs a cell array; x is a double"),
        ("x = 5; x{2} = 1;", r"t\.m:1:8: brace indexing '\{\}' needs a cell array; x is a double"),
        ("c = {1, 2}; y = c{:};", r"t\.m:1:17: c\{:\} must select exactly one cell; it selects 2"),
        ("s(2).m = 1;", r"t\.m:1:1: struct arrays \(s\(i\)\.field\) are not supported"),
        ("x = [1 2 3]; x(2) = [];", r"t\.m:1:14: deleting elements \(x\(\.\.\.\) = \[\]\) is not supported"),
        ("x = [1 2 3]; x([1 2]) = [1 2 3];", r"t\.m:1:14: x\(\.\.\.\) = \.\.\.: 2 positions but 3 values"),
        ("y = 1:3:end;", r"t\.m:1:9: unexpected 'end' in an expression"),
        ("y = pi(1, 2);", r"t\.m:1:5: pi\(\) takes 0 arguments; got 2"),
        ("[a, b] = 5;", r"t\.m:1:10: only a function call can give 2 outputs"),
        ("x = 'a':'c'; y = x{1};", r"t\.m:1:18: brace indexing"),
        ("y = 1; y(2).z = 3;", r"t\.m:1:8: struct arrays"),
        ("y = [1 2] && 1;", r"t\.m:1:11: operator '&&': operands must be scalar logical values"),
    ],
)
def test_runtime_errors_name_the_position(source, message):
    with pytest.raises(MFileError, match=message):
        run_source(source, "t.m")


def test_construct_name_of_refused_functions_and_commands():
    for source, construct in [("eval('x = 1')", "eval"), ("load data.mat", "load"),
                              ("x = load('data.mat');", "load"), ("system('ls');", "system"),
                              ("display(1)", "display"), ("fid = fopen('a.txt');", "fopen"),
                              ("clear global", "clear"), ("format long", "format")]:
        with pytest.raises(MFileError) as err:
            run_source(source, "t.m")
        assert err.value.construct == construct, source
        assert (err.value.line, err.value.column) == (1, source.index(construct) + 1)


def test_printing_functions_give_no_output_value():
    for source, construct in [("x = disp(1);", "disp"), ("x = warning('w');", "warning")]:
        with pytest.raises(MFileError, match=r"gives no output value") as err:
            run_source(source, "t.m")
        assert err.value.construct == construct


def test_logical_values():
    x = num("x = [1 2 3] > 1;")
    assert x.dtype == bool and x.tolist() == [[False, True, True]]
    assert num("x = true + true;")[0, 0] == 2  # arithmetic on logicals is double
