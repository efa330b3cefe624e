"""Read spacecraft descriptions from files and report every problem at once.

``load(path)`` reads a YAML description or an SDT ``.m`` data file, resolves the
sub-files it names, validates the result and returns a
:class:`~satdyn.description.Spacecraft`. Every problem becomes one line of a
:class:`~satdyn.errors.DescriptionError`: ``<file>:<line>:<col>: <field path>:
<what is wrong>; got <value>``.
"""

from __future__ import annotations

import difflib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from ..core.tree import bulk_allocation
from ..errors import DescriptionError, Problem, SubfileError
from . import schema
from .files import resolve_subfile, subfile_root as _subfile_root
from .safe_yaml import parse_yaml
from .fe import expand_fe_body, is_fe_body
from .physics import DEFER, physics_ok
from .schema import Spacecraft
from .uncertain import (UncertainReal, extract_uncertain, format_path, inline_uncertain, parse_path, path_problems,
                        spread_damping)

__all__ = ["load", "load_with_messages", "LoadResult", "loads", "validate", "dump_yaml",
           "format_path"]

#: Sub-files may nest this deep (a guard against runaway recursion).
MAX_FILE_DEPTH = 32

_BODY_TAGS = {"rigid", "flexible", "spinner", "assembly", "clamped", "revolute"}


def _all_field_names() -> list[str]:
    names: set[str] = set()
    for obj in vars(schema).values():
        if isinstance(obj, type) and issubclass(obj, schema._Frozen) and obj is not schema._Frozen:
            names.update(obj.model_fields)
    return sorted(names | {"file", "dcm", "axis", "angle"})


_FIELD_NAMES = _all_field_names()

#: The keys each tagged kind of object accepts (for "unknown key" messages).
_TAG_FIELDS = {"clamped": schema.Clamped, "revolute": schema.Revolute, "rigid": schema.RigidBody,
               "flexible": schema.FlexibleBody, "spinner": schema.SpinningTop, "assembly": schema.Assembly}


def _unknown_key(raw_loc: tuple, key: str) -> str:
    """``unknown key 'x'`` with a close valid key of that object, or the keys it accepts."""
    tag = raw_loc[-2] if len(raw_loc) >= 2 and raw_loc[-2] in _TAG_FIELDS else None
    allowed = sorted(_TAG_FIELDS[tag].model_fields) if tag else _FIELD_NAMES
    guess = [g for g in difflib.get_close_matches(key, allowed, n=2, cutoff=0.6) if g != key]
    if guess:
        return f"unknown key {key!r} (did you mean {guess[0]!r}?)"
    if tag:
        what = {"clamped": "a clamped joint", "revolute": "a revolute joint"}.get(tag, f"a {tag} body")
        return f"unknown key {key!r}: {what} has the keys {', '.join(allowed)}"
    return f"unknown key {key!r}"


def load(path: str | Path, globals: Mapping[str, Any] | None = None, *,
         subfile_root: str | Path | None = None, **options: Any) -> Spacecraft:
    """Read and validate a spacecraft description file.

    Parameters
    ----------
    path : str or Path
        A YAML file (``.yaml``/``.yml``) or an SDT MATLAB data file (``.m``).
        Sub-files named by the description are resolved beside the file that
        names them, and must lie in the folder tree of ``path``
        (:mod:`satdyn.description.files`).
    globals : mapping, optional
        Values of the global variables an SDT ``.m`` file declares (``global
        angles``), e.g. ``{"angles": [10, 20, -5, -25]}``: numbers, lists (a flat
        list is a row vector) or numpy arrays. Only for ``.m`` files: YAML has no
        globals.
    subfile_root : str or Path, optional
        A wider folder tree sub-files may come from (symbolic links are followed
        only inside it); default the folder of ``path``.
    **options
        ``limits`` (a :class:`satdyn.legacy.mlang.Limits`: the YAML limits, the
        number of bodies and everything the SDT reader bounds) and, for ``.m``
        files, ``ignored_fields``.

    Returns
    -------
    Spacecraft
        What the ``.m`` files print is dropped: :func:`load_with_messages` returns it.

    Raises
    ------
    DescriptionError
        With every problem found, each naming its file, field path and value.
    MFileError
        When an ``.m`` file uses a construct outside the supported subset, or a
        global given is declared by no data file.

    Examples
    --------
    >>> import satdyn
    >>> sc = load(satdyn.EXAMPLES / "Spacecraft1.yaml")
    >>> [a.name for a in sc.appendages]
    ['Solar Array', 'Antenna']
    """
    return load_with_messages(path, globals, subfile_root=subfile_root, **options).spacecraft


@dataclass(frozen=True)
class LoadResult:
    """A description read from a file, and what its SDT data files printed.

    Attributes
    ----------
    spacecraft : Spacecraft
        The validated description.
    messages : list of str
        The lines printed by the ``.m`` files (``disp``, ``fprintf``, ``warning``),
        in order; empty for YAML files without ``.m`` sub-files.
    """

    spacecraft: Spacecraft
    messages: list = field(default_factory=list)


def load_with_messages(path: str | Path, globals: Mapping[str, Any] | None = None, *,
                       subfile_root: str | Path | None = None, **options: Any) -> LoadResult:
    """Like :func:`load`, also returning the lines the SDT data files printed.

    Examples
    --------
    >>> result = load_with_messages(EXAMPLES / "FOUR_CMGs.m", globals={"angles": [10, 20, -5, -25]})  # doctest: +SKIP
    >>> result.messages  # doctest: +SKIP
    ['Angular configuration: 10 20 -5 -25']
    """
    path = Path(path)
    if globals:
        if path.suffix.lower() != ".m":
            raise DescriptionError(
                [Problem("", f"globals apply to SDT .m files; {path.name} is not one "
                             f"(got globals {', '.join(sorted(globals))})")], source=path)
        options = {**options, "globals": dict(globals)}
    messages: list[str] = []
    if not path.is_file():
        what = "is a directory, not a file" if path.is_dir() else "file not found"
        raise DescriptionError([Problem("", what)], source=path)
    options = _internal_options(options, _subfile_root(path, subfile_root))
    options[_MESSAGES] = messages
    spacecraft = _load(path, stack=(), cache={}, options=options)
    return LoadResult(spacecraft, messages)


#: Keys of the internal state threaded through the loaders with the options:
#: the lines printed, the sub-file root, the bodies counted so far, the bodies
#: that could not be read from their files (FE results, sub-files).
_MESSAGES, _ROOT, _BODIES, _UNREAD = "_messages", "_root", "_bodies", "_unread"
_INTERNAL = (_MESSAGES, _ROOT, _BODIES, _UNREAD)


def _internal_options(options: dict, root: Path) -> dict:
    from ..legacy.mlang.limits import Limits

    options = dict(options)
    options.setdefault("limits", None)
    options["limits"] = options["limits"] or Limits()
    options[_ROOT] = root
    options[_BODIES] = [0]
    return options


def loads(text: str, *, source: str = "<string>", base_dir: str | Path | None = None,
          subfile_root: str | Path | None = None, **options: Any) -> Spacecraft:
    """Validate a YAML description given as text.

    Sub-files are resolved in ``base_dir`` (default the current folder) and
    must lie in its folder tree, or in ``subfile_root`` when given.
    """
    base = Path(base_dir) if base_dir is not None else Path.cwd()
    options = _internal_options(options, _subfile_root(base, subfile_root))
    data, node = _parse_yaml(text, source, options["limits"])
    return _from_yaml_data(data, node, source, base, stack=(), cache={}, options=options)


def validate(data: Mapping[str, Any], *, source: str | None = None) -> Spacecraft:
    """Validate a description given as a plain mapping (as ``yaml.safe_load`` returns).

    Raises :class:`DescriptionError` listing every problem.
    """
    return _validate(data, source=source)


def dump_yaml(spacecraft: Spacecraft) -> str:
    """The description as YAML text, every default written out (uncertain numbers inline)."""
    data = spacecraft.model_dump(exclude={"uncertain"})
    return yaml.safe_dump(inline_uncertain(data, spacecraft.uncertain), sort_keys=False)


# --------------------------------------------------------------------- internals


def _load(path: Path, stack: tuple[Path, ...], cache: dict, options: dict) -> Spacecraft:
    resolved = path.resolve()
    if resolved in stack:
        chain = " -> ".join(p.name for p in (*stack, resolved))
        raise DescriptionError([Problem("", f"sub-files form a cycle: {chain}")], source=stack[-1])
    if len(stack) >= MAX_FILE_DEPTH:
        raise DescriptionError([Problem("", f"sub-files nest deeper than {MAX_FILE_DEPTH} levels")], source=path)
    if resolved in cache:
        return cache[resolved]
    if not path.is_file():
        what = "is a directory, not a file" if path.is_dir() else "file not found"
        raise DescriptionError([Problem("", what)], source=path)
    suffix = path.suffix.lower()
    if suffix == ".m":
        result = _load_sdt(path, options)
    elif suffix in (".yaml", ".yml"):
        text = _read_text(path, options["limits"].max_yaml_bytes)
        data, node = _parse_yaml(text, str(path), options["limits"])
        result = _from_yaml_data(data, node, str(path), path.parent, (*stack, resolved), cache, options)
    else:
        raise DescriptionError(
            [Problem("", f"unknown file type {path.suffix!r}: expected .yaml, .yml or .m")], source=path
        )
    cache[resolved] = result
    return result


def _read_text(path: Path, limit: int) -> str:
    """The text of a YAML file, reading no more than the size limit allows."""
    try:
        with path.open("rb") as f:
            data = f.read(limit + 1)
    except OSError as err:
        raise DescriptionError([Problem("", f"cannot read the file ({err.strerror or err})")],
                               source=path) from err
    if len(data) > limit:
        raise DescriptionError([Problem("", f"the file is larger than the limit of {limit:,} bytes "
                                            "(limit max_yaml_bytes)")], source=path)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as err:
        # the bytes are not shown: the file may not be a description at all
        raise DescriptionError([Problem("", f"is not a UTF-8 text file (invalid byte at offset {err.start})")],
                               source=path) from None


def _load_sdt(path: Path, options: dict) -> Spacecraft:
    from ..legacy.sdt import read_sdt_file

    reader_options = {k: v for k, v in options.items() if k not in _INTERNAL}
    sdt = read_sdt_file(path, subfile_root=options.get(_ROOT), **reader_options)
    options.get(_MESSAGES, []).extend(sdt.messages)
    return _validate(sdt.data, source=str(path), locations=sdt.locations)


class _Nodes:
    """The YAML node tree of a text, for the line numbers of problems."""

    def __init__(self, root: yaml.Node):
        self.root = root


def _parse_yaml(text: str, source: str, limits=None) -> tuple[Any, _Nodes]:
    data, root = parse_yaml(text, source, limits)
    if data is None:
        raise DescriptionError([Problem("", "the file is empty: expected a mapping with 'hub' and 'appendages'",
                                        source=source)])
    if not isinstance(data, dict):
        raise DescriptionError(
            [Problem("", "the file must contain a mapping with 'hub' and 'appendages'", _type_name(data), source)]
        )
    return data, _Nodes(root)


def _type_name(value: Any) -> str:
    return type(value).__name__


def _from_yaml_data(
    data: dict, node: yaml.Node | None, source: str, base: Path, stack: tuple, cache: dict, options: dict
) -> Spacecraft:
    problems: list[Problem] = []
    # the bodies of this file, its sub-files' counted each use; the bodies not read from their files
    options = {**options, _BODIES: [0], _UNREAD: []}
    data = _resolve_files(data, (), base, source, node, stack, cache, options, problems)
    if problems:
        # the rest of the file is validated too, so that every problem shows at once; what is
        # found inside a body that could not be read from its file is the consequence of that
        unread = [format_path(loc) for loc in options[_UNREAD]]
        try:
            _validate(data, source=source, node=node)
        except DescriptionError as err:
            problems += [p for p in err.problems if p.source not in (None, source) or
                         not any(_within(p.path, body) for body in unread)]
            problems.sort(key=lambda p: (p.source != source, p.line or 0))   # in the order of the file
        raise DescriptionError(problems, source=source)
    return _validate(data, source=source, node=node)


def _within(path: str, body: str) -> bool:
    """Whether the field path ``path`` is ``body`` or lies inside it."""
    return path == body or path.startswith((body + ".", body + "["))


def _resolve_files(value, loc, base, source, node, stack, cache, options, problems):
    """Replace every ``{type: assembly, file: ...}`` by the sub-file's content."""
    if isinstance(value, dict):
        if is_fe_body(value):
            return _fe_body(value, loc, base, source, node, stack, cache, options, problems)
        if "file" in value and value.get("type") == "assembly":
            extra = set(value) - {"type", "file"}
            if extra:
                problems.append(_problem(loc, f"an assembly read from a file takes no other keys; "
                                              f"got {sorted(extra)}", None, source, node))
                options[_UNREAD].append(loc)
                return value
            name = value["file"]
            if not isinstance(name, str) or not name:
                problems.append(_problem((*loc, "file"), "must be a file name", name, source, node))
                options[_UNREAD].append(loc)
                return value
            try:
                path = resolve_subfile(name, base, options[_ROOT])
            except SubfileError as err:
                problems.append(_problem((*loc, "file"), str(err), name, source, node))
                options[_UNREAD].append(loc)
                return value
            try:
                sub = _load(path, stack, cache, options)
            except DescriptionError as err:
                if not err.problems or err.problems[0].path or err.source is None:
                    raise
                # file-level problem of the sub-file: say who named it
                p = err.problems[0]
                problems.append(_problem((*loc, "file"), f"{p.message} ({base / name})", None, source, node))
                options[_UNREAD].append(loc)
                return value
            _charge_bodies(sub, cache, options, (*loc, "file"), source, node)
            dumped = inline_uncertain(sub.model_dump(exclude={"uncertain"}), sub.uncertain)
            return {"type": "assembly", "hub": dumped["hub"], "appendages": dumped["appendages"]}
        return {k: _resolve_files(v, (*loc, k), base, source, node, stack, cache, options, problems)
                for k, v in value.items()}
    if isinstance(value, list):
        return [_resolve_files(v, (*loc, i), base, source, node, stack, cache, options, problems)
                for i, v in enumerate(value)]
    return value


def _charge_bodies(sub: Spacecraft, cache: dict, options: dict, loc, source, node) -> None:
    """Count the bodies a sub-file brings into the file using it, before copying them in.

    A file's count is its sub-files' counts (each use counted) plus its own bodies,
    so the bound holds for the expanded tree of the top file, whatever the fan-out."""
    key = ("bodies", id(sub))
    if key not in cache:
        cache[key] = (sub, _count_bodies(sub))  # the object is kept so that its id stays unique
    counter = options[_BODIES]
    counter[0] += cache[key][1]
    limit = options["limits"].max_bodies
    if counter[0] > limit:
        raise DescriptionError([_problem(loc, f"the description has more than {limit:,} bodies once its "
                                              "sub-files are expanded, each use counted (limit max_bodies)",
                                         None, source, node)], source=source)


def _count_bodies(spacecraft) -> int:
    count, stack = 0, [spacecraft.appendages]
    while stack:
        appendages = stack.pop()
        count += len(appendages)
        stack.extend(a.body.appendages for a in appendages if a.body.type == "assembly")
    return count


def _fe_body(value, loc, base, source, node, stack, cache, options, problems):
    """A beam or a flexible body read from FE results, expanded into a flexible body (description/fe.py)."""
    from ..errors import FEError

    def open_file(name: str, field: tuple) -> Path:
        try:  # the sub-file rule of every description file (description/files.py)
            return resolve_subfile(name, base, options[_ROOT])
        except SubfileError as err:
            raise FEError(str(err)) from err

    body, found = expand_fe_body(value, open_file)
    for path, message, got in found:
        problems.append(_problem((*loc, *path), message, got, source, node))
    if body is None:
        options[_UNREAD].append(loc)
    if body is not None and body.get("appendages"):   # what it carries at its ports may be FE bodies too
        body["appendages"] = _resolve_files(body["appendages"], (*loc, "appendages"), base, source, node,
                                            stack, cache, options, problems)
    return value if body is None else body


def _validate(data, *, source=None, node=None, locations=None) -> Spacecraft:
    with bulk_allocation():
        return _validate_data(data, source, node, locations)


def _validate_data(data, source, node, locations) -> Spacecraft:
    if isinstance(data, Mapping) and "uncertain" not in data:
        plain = _plain_description(data)
        if plain is not None:
            return plain
    specs: dict = {}
    if isinstance(data, Mapping):
        data, specs = _uncertain_specs(data, source, node, locations)
    try:
        spacecraft = _model_validate(data)
    except ValidationError as err:
        problems = [_from_pydantic(e, data, source, node, locations) for e in err.errors()]
        problems += specs.pop(_PROBLEMS, [])
        raise DescriptionError(problems, source=source) from None
    problems = specs.pop(_PROBLEMS, [])
    specs = spread_damping(spacecraft, specs)
    problems += [_problem(loc, message, value, source, node, locations)
                 for loc, message, value in path_problems(spacecraft, specs)]
    if problems:
        raise DescriptionError(problems, source=source)
    return spacecraft.model_copy(update={"uncertain": specs}) if specs else spacecraft


_PROBLEMS = "_problems"


def _plain_description(data: Mapping) -> Spacecraft | None:
    """The description validated at once, when it has no uncertain number and no problem; else None.

    An uncertain number (a mapping with ``nominal``, an :class:`UncertainReal`) is never a valid value
    of a description's numeric fields (strict floats), so a raw description that validates as it is
    holds none, and the search for them (a walk over every list of the data) can be skipped. Anything
    else, a problem included, goes the full way, which finds the uncertain numbers and words the
    problems.
    """
    try:
        spacecraft = Spacecraft.model_validate(dict(data), context={DEFER: True})
    except ValidationError:
        return None
    return spacecraft if physics_ok(spacecraft) else None


def _model_validate(data) -> Spacecraft:
    """``Spacecraft.model_validate`` with the physics checks of all bodies in one batched pass.

    Any problem, or a value within rounding of a threshold, and the description is validated
    again body by body, which reports every problem as the objects' own checks word them.
    """
    try:
        spacecraft = Spacecraft.model_validate(data, context={DEFER: True})
    except ValidationError:
        return Spacecraft.model_validate(data)
    return spacecraft if physics_ok(spacecraft) else Spacecraft.model_validate(data)


def _uncertain_specs(data: Mapping, source, node, locations) -> tuple[dict, dict]:
    """Take the uncertain numbers out of raw data: (nominal data, {path: UncertainReal})."""
    nominal, found = extract_uncertain(dict(data))
    explicit = nominal.pop("uncertain", None) or {}
    problems: list[Problem] = []
    if not isinstance(explicit, Mapping):
        problems.append(_problem(("uncertain",), "must be a mapping from field paths to parameters", explicit,
                                 source, node, locations))
        explicit = {}
    for path, spec in explicit.items():
        try:
            loc = parse_path(str(path))
        except ValueError as err:
            problems.append(_problem(("uncertain",), str(err), None, source, node, locations))
            continue
        if loc in found:
            problems.append(_problem(loc, "is made uncertain twice (inline and in 'uncertain')", None, source,
                                     node, locations))
        found[loc] = spec
    specs: dict = {}
    for loc, spec in found.items():
        if isinstance(spec, UncertainReal):
            specs[format_path(loc)] = spec
            continue
        if not isinstance(spec, Mapping):
            problems.append(_problem(loc, "must be an uncertain number {name, nominal, and one of percentage, "
                                          "range or plusminus}", spec, source, node, locations))
            continue
        spec = dict(spec)
        spec.setdefault("name", "_".join(str(p) for p in loc))
        try:
            specs[format_path(loc)] = UncertainReal.model_validate(spec)
        except ValidationError as err:
            for e in err.errors():
                message = e["msg"].removeprefix("Value error, ")
                if e["type"] == "extra_forbidden":
                    message = f"unknown key {e['loc'][-1]!r} of an uncertain number (expected name, nominal, " \
                              "percentage, range or plusminus)"
                value = e.get("input")
                if e["type"] == "extra_forbidden" or isinstance(value, (dict, list)):
                    value = None  # the message says what was found
                problems.append(_problem((*loc, *e["loc"]), message, value, source, node, locations))
    if problems:
        specs[_PROBLEMS] = problems
    return nominal, specs


def _from_pydantic(error: dict, data, source, node, locations) -> Problem:
    loc = tuple(part for part in error["loc"] if part not in _BODY_TAGS)
    kind = error["type"]
    value = error.get("input")
    message = error["msg"]
    if message.startswith("Value error, "):
        message = message[len("Value error, "):]
    if kind == "extra_forbidden":
        key = str(loc[-1]) if loc else ""
        message = _unknown_key(tuple(error["loc"]), key)
        value = None
    elif kind == "missing":
        message = "is required"
        value = None
    elif kind in ("union_tag_invalid", "union_tag_not_found"):
        tag = error.get("ctx", {}).get("tag", "")
        expected = error.get("ctx", {}).get("expected_tags", "")
        message = f"'type' must be one of {expected}" + (f"; got {tag!r}" if tag else " (missing 'type')")
        value = None
    elif kind in ("model_type", "dict_type", "model_attributes_type"):
        message = "must be a mapping"
    elif kind == "float_type":
        message = "must be a number, not true/false" if isinstance(value, bool) else "must be a number"
    elif kind in ("less_than_equal", "greater_than_equal") and \
            abs(float(error.get("ctx", {}).get("le", error.get("ctx", {}).get("ge", 0)))) == schema.MAX_MAGNITUDE:
        message = f"is outside the numeric domain of satdyn (magnitudes up to {schema.MAX_MAGNITUDE:g})"
    if isinstance(value, (dict, list)) and kind == "value_error":
        value = None  # the message already says what was found
    return _problem(loc, message, value, source, node, locations)


def _problem(loc, message, value, source, node=None, locations=None) -> Problem:
    if locations:
        return _sdt_problem(loc, message, value, source, locations)
    line = column = None
    if node is not None:
        mark = _yaml_mark(node.root, loc)
        if mark is not None:
            line, column = mark.line + 1, mark.column + 1
    return Problem(format_path(loc), message, value, source, line, column)


def _sdt_problem(loc, message, value, source, locations) -> Problem:
    """Name the SDT variable (``SA{2}.m``) and the line that set it."""
    for n in range(len(loc), -1, -1):
        where = locations.get(tuple(loc[:n]))
        if where is not None:
            rest = loc[n:]
            path = where.sdt_name + ("" if not rest else " " + format_path(rest))
            return Problem(path, message, value, where.source, where.line, where.column)
    return Problem(format_path(loc), message, value, source)


def _yaml_mark(node: yaml.Node, loc: tuple):
    """The position of the deepest YAML node along ``loc``."""
    mark = node.start_mark
    for part in loc:
        if isinstance(node, yaml.MappingNode):
            for key_node, value_node in node.value:
                if getattr(key_node, "value", None) == part:
                    mark, node = key_node.start_mark, value_node
                    break
            else:
                return mark
        elif isinstance(node, yaml.SequenceNode) and isinstance(part, int) and part < len(node.value):
            node = node.value[part]
            mark = node.start_mark
        else:
            return mark
    return mark
