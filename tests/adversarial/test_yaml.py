"""The YAML reader builds plain data only, bounded, and refuses YAML 1.1 surprises."""

from __future__ import annotations

import time

import pytest

import satdyn
from satdyn.description.loading import loads
from satdyn.errors import DescriptionError
from satdyn.legacy.mlang import Limits

BASE = (EXAMPLES := satdyn.EXAMPLES) / "Spacecraft1.yaml"


def _sat(mass="100", extra=""):
    return ("hub: {name: H, mass: %s, cg: [0, 0, 0], inertia: {xx: 1, yy: 1, zz: 1}}\nappendages: []\n%s"
            % (mass, extra))


def _message(text, **options) -> str:
    with pytest.raises(DescriptionError) as info:
        loads(text, source="sat.yaml", **options)
    return str(info.value)


@pytest.mark.parametrize("word", ["yes", "no", "on", "off", "Yes", "OFF"])
def test_yaml_1_1_booleans_are_refused(word):
    assert f"'{word}' is a YAML 1.1 boolean" in _message(_sat(word))


@pytest.mark.parametrize("number", ["012", "0x10", "0b11", "1:30", "190:20:30.15", "0o7"])
def test_yaml_1_1_numbers_are_refused(number):
    assert "octal, hexadecimal, binary or base-60" in _message(_sat(number))


@pytest.mark.parametrize("mass", ["true", "false"])
def test_a_boolean_is_not_a_number(mass):
    assert "sat.yaml:1:" in _message(_sat(mass)) and "hub.mass" in _message(_sat(mass))


@pytest.mark.parametrize("tag", ["!!set {a, b}", "!!python/object/apply:os.system ['echo hi']",
                                 "!!binary aGk=", "!!timestamp 2020-01-01", "!!omap [a: 1]", "!custom 3",
                                 "!!python/name:os.system"])
def test_tags_other_than_plain_data_are_refused(tag):
    assert "is not accepted" in _message(_sat("100", f"extra: {tag}\n"))


def test_a_date_stays_text():
    assert "unknown key 'note'" in _message(_sat("100", "note: 2020-01-01\n"))


@pytest.mark.parametrize("key", ["[1, 2]", "{a: 1}", "3", "null", "true"])
def test_keys_must_be_text(key):
    assert "keys must be text" in _message(_sat("100", f"? {key}\n: 1\n"))


def test_huge_integers_are_refused():
    assert "an integer of 5000 digits" in _message(_sat("1" * 5000))


def test_alias_bomb_is_refused_before_building():
    lines = ['a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
    for prev, name in zip("abcdefgh", "bcdefghi"):
        lines.append(f"{name}: &{name} [" + ", ".join([f"*{prev}"] * 9) + "]")
    start = time.perf_counter()
    message = _message("\n".join(lines))
    assert "once its aliases are expanded" in message and time.perf_counter() - start < 5


def test_recursive_alias_and_deep_nesting_are_refused():
    assert "recursive structure" in _message("a: &a [*a]\n")
    assert "nests deeper than 200 levels" in _message("a: " + "[" * 300 + "]" * 300)


def test_limits_can_be_widened_and_narrowed():
    assert "nests deeper than 3 levels" in _message(_sat(), limits=Limits(max_yaml_depth=3))
    assert "more than 10 values" in _message(_sat(), limits=Limits(max_yaml_nodes=10))
    assert "larger than the limit of 10" in _message(_sat(), limits=Limits(max_yaml_bytes=10))
    assert loads(_sat(), limits=Limits(max_yaml_depth=1000)).hub.mass == 100


def test_aliases_of_plain_data_still_work():
    sc = loads("hub: &h {name: H, mass: 100, cg: [0, 0, 0], inertia: &i {xx: 1, yy: 1, zz: 1}}\n"
               "appendages:\n  - {name: A, anchor: [1, 0, 0], body: {type: rigid, mass: 1, cg: [0, 0, 0], "
               "inertia: *i}}\n")
    assert sc.appendages[0].body.inertia == sc.hub.inertia


def test_non_utf8_file_is_refused_without_its_bytes(tmp_path):
    path = tmp_path / "sat.yaml"
    path.write_bytes(b"hub: \xff\xfe secret")
    with pytest.raises(DescriptionError, match="not a UTF-8 text file") as info:
        satdyn.load(path)
    assert "secret" not in str(info.value)


def test_duplicate_keys_still_refused():
    assert "duplicate key 'hub'" in _message(_sat() + "hub: {}\n")
