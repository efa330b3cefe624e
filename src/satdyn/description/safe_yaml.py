"""The YAML reader of descriptions: plain data only, bounded, unambiguous.

A description file is untrusted input. This reader

- builds only mappings, lists, text, decimal numbers, ``true``/``false`` and
  ``null``; every other tag (``!!python/...``, ``!!set``, ``!!binary``,
  ``!!timestamp``, ``!!omap`` ...) is refused, and a date stays text;
- refuses what YAML 1.1 reads differently from what a person reads: the booleans
  ``yes``/``no``/``on``/``off`` (which would be 1 and 0 kg), octal ``012`` (10)
  and base-60 ``1:30`` (90) numbers: quote them for text, write ``true``/``false``
  or a decimal number;
- refuses duplicate keys (one would be dropped), keys that are not text, and
  integers of more than :data:`MAX_INT_DIGITS` digits;
- counts the nodes of the document *with its aliases expanded*, and its nesting
  depth, before building anything: an alias bomb (``&a [*a, *a, ...]`` nested
  nine times, 10⁹ nodes from 1 kB) is refused in microseconds, and a recursive
  alias is refused.

The limits are :attr:`Limits.max_yaml_bytes`, :attr:`Limits.max_yaml_nodes` and
:attr:`Limits.max_yaml_depth` of :class:`satdyn.legacy.mlang.Limits`.
"""

from __future__ import annotations

import re

import yaml

from ..errors import DescriptionError, Problem
from ..legacy.mlang.limits import Limits

__all__ = ["parse_yaml", "MAX_INT_DIGITS"]

#: Longest integer accepted (a longer one is far outside the numeric domain anyway).
MAX_INT_DIGITS = 30

_REFUSED = "tag:satdyn,2026:yaml-1.1"
_Base = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def _resolvers() -> dict:
    """YAML 1.2-like implicit types: only true/false, decimal ints and floats, null."""
    keep = {"tag:yaml.org,2002:null", "tag:yaml.org,2002:merge", "tag:yaml.org,2002:value"}
    table: dict = {}
    for first, entries in yaml.resolver.Resolver.yaml_implicit_resolvers.items():
        table[first] = [(tag, rx) for tag, rx in entries if tag in keep]
    own = [
        ("tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), "tTfF"),
        (_REFUSED, re.compile(r"^(?:yes|Yes|YES|no|No|NO|on|On|ON|off|Off|OFF)$"), "yYnNoO"),
        ("tag:yaml.org,2002:int", re.compile(r"^[-+]?(?:0|[1-9][0-9_]*)$"), "-+0123456789"),
        ("tag:yaml.org,2002:float", re.compile(
            r"^(?:[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)(?:[eE][-+]?[0-9]+)?"
            r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$"), "-+0123456789."),
        # octal, hexadecimal, binary and base-60 numbers of YAML 1.1
        (_REFUSED, re.compile(r"^[-+]?(?:0[0-7_]+|0[xob][0-9a-fA-F_]+|[0-9][0-9_]*(?::[0-5]?[0-9])+(?:\.[0-9_]*)?)$"),
         "-+0123456789"),
    ]
    for tag, rx, firsts in own:
        for ch in firsts:
            table.setdefault(ch, []).append((tag, rx))
    # the decimal int, then the YAML 1.1 numbers refused, then the float (which would take 012)
    order = {"tag:yaml.org,2002:bool": 0, "tag:yaml.org,2002:int": 1, _REFUSED: 2, "tag:yaml.org,2002:float": 3}
    for entries in table.values():
        entries.sort(key=lambda e: order.get(e[0], 4))
    return table


class _Loader(_Base):
    """libyaml's parser (when available) with :func:`_resolvers` and plain-data constructors."""

    yaml_implicit_resolvers = _resolvers()
    yaml_constructors: dict = {}
    yaml_multi_constructors: dict = {}


def _error(node: yaml.Node, message: str) -> yaml.constructor.ConstructorError:
    return yaml.constructor.ConstructorError(None, None, message, node.start_mark)


def _mapping(loader: _Loader, node: yaml.MappingNode) -> dict:
    loader.flatten_mapping(node)
    mapping: dict = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        if not isinstance(key, str):
            raise _error(key_node, f"keys must be text; got a {_kind(key_node, key)} key")
        if key in mapping:
            raise _error(key_node, f"duplicate key {key!r} (the first one would be silently lost)")
        mapping[key] = loader.construct_object(value_node, deep=True)
    return mapping


def _kind(node: yaml.Node, value) -> str:
    if isinstance(node, yaml.SequenceNode):
        return "list"
    if isinstance(node, yaml.MappingNode):
        return "mapping"
    return type(value).__name__


def _sequence(loader: _Loader, node: yaml.SequenceNode) -> list:
    return [loader.construct_object(child, deep=True) for child in node.value]


def _int(loader: _Loader, node: yaml.ScalarNode) -> int:
    text = loader.construct_scalar(node).replace("_", "")
    digits = len(text.lstrip("+-"))
    if digits > MAX_INT_DIGITS:
        raise _error(node, f"an integer of {digits} digits is outside the numeric domain "
                           f"(at most {MAX_INT_DIGITS} digits)")
    return int(text)


def _refused(loader: _Loader, node: yaml.ScalarNode):
    text = loader.construct_scalar(node)
    if text.lower() in ("yes", "no", "on", "off"):
        raise _error(node, f"{text!r} is a YAML 1.1 boolean, read as 1 or 0 by some tools: write true or "
                           "false, or quote it for a text")
    raise _error(node, f"{text!r} is an octal, hexadecimal, binary or base-60 number in YAML 1.1: write a "
                       "decimal number, or quote it for a text")


def _other(loader: _Loader, suffix_or_node, node: yaml.Node | None = None):
    node = node if node is not None else suffix_or_node
    raise _error(node, f"the tag {node.tag!r} is not accepted: a description holds only mappings, lists, "
                       "text, numbers, true/false and null")


for _tag, _fn in (("tag:yaml.org,2002:map", _mapping), ("tag:yaml.org,2002:seq", _sequence),
                  ("tag:yaml.org,2002:str", yaml.constructor.SafeConstructor.construct_yaml_str),
                  ("tag:yaml.org,2002:null", yaml.constructor.SafeConstructor.construct_yaml_null),
                  ("tag:yaml.org,2002:bool", yaml.constructor.SafeConstructor.construct_yaml_bool),
                  ("tag:yaml.org,2002:float", yaml.constructor.SafeConstructor.construct_yaml_float),
                  ("tag:yaml.org,2002:int", _int), (_REFUSED, _refused), (None, _other)):
    _Loader.add_constructor(_tag, _fn)


def _check_size(root: yaml.Node, limits: Limits) -> str | None:
    """Nodes and depth of the document with aliases expanded, without expanding them."""
    size: dict[int, int] = {}
    depth: dict[int, int] = {}
    active: set[int] = set()
    stack = [(root, False)]
    while stack:
        node, done = stack.pop()
        key = id(node)
        if done:
            active.discard(key)
            children = _children(node)
            size[key] = 1 + sum(size[id(c)] for c in children)
            depth[key] = 1 + max((depth[id(c)] for c in children), default=0)
            if size[key] > limits.max_yaml_nodes:
                return (f"the document has more than {limits.max_yaml_nodes:,} values once its aliases "
                        "are expanded (limit max_yaml_nodes)")
            if depth[key] > limits.max_yaml_depth:
                return f"the document nests deeper than {limits.max_yaml_depth} levels (limit max_yaml_depth)"
            continue
        if key in size:
            continue
        if key in active:
            return "an alias refers to a node that contains it (a recursive structure)"
        active.add(key)
        stack.append((node, True))
        stack.extend((c, False) for c in _children(node) if id(c) not in size)
        if len(stack) > limits.max_yaml_nodes:
            return f"the document has more than {limits.max_yaml_nodes:,} values (limit max_yaml_nodes)"
    return None


def _children(node: yaml.Node) -> list:
    if isinstance(node, yaml.SequenceNode):
        return node.value
    if isinstance(node, yaml.MappingNode):
        return [n for pair in node.value for n in pair]
    return []


def parse_yaml(text: str, source: str, limits: Limits | None = None):
    """Parse one YAML document: ``(data, root node)``.

    Raises
    ------
    DescriptionError
        One problem with the line and column, for invalid YAML, a refused
        construct or a limit.

    Examples
    --------
    >>> parse_yaml("mass: 12.5\\nname: Hub", "sat.yaml")[0]
    {'mass': 12.5, 'name': 'Hub'}
    >>> try:
    ...     parse_yaml("mass: yes", "sat.yaml")
    ... except DescriptionError as err:
    ...     print(err.problems[0].line, err.problems[0].message[:38])
    1 invalid YAML: 'yes' is a YAML 1.1 boolean
    """
    limits = limits or Limits()
    if len(text) > limits.max_yaml_bytes:
        raise DescriptionError([Problem("", f"the file is larger than the limit of {limits.max_yaml_bytes:,} "
                                            "characters (limit max_yaml_bytes)", source=source)])
    loader = _Loader(text)
    try:
        root = loader.get_single_node()
        if root is None:
            return None, None
        problem = _check_size(root, limits)
        if problem:
            raise DescriptionError([Problem("", problem, source=source, line=root.start_mark.line + 1,
                                            column=root.start_mark.column + 1)])
        data = loader.construct_document(root)
    except yaml.MarkedYAMLError as err:
        mark = err.problem_mark or err.context_mark
        message = f"invalid YAML: {err.problem or err.context}"
        line = mark.line + 1 if mark else None
        column = mark.column + 1 if mark else None
        raise DescriptionError([Problem("", message, source=source, line=line, column=column)]) from err
    except yaml.YAMLError as err:
        raise DescriptionError([Problem("", f"invalid YAML: {err}", source=source)]) from err
    except RecursionError:
        raise DescriptionError([Problem("", "the document nests too deeply", source=source)]) from None
    finally:
        loader.dispose()
    return data, root
