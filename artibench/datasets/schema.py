"""Strict checks of configuration files by pydantic: unknown keys refused with "did you mean …",
every type error named by file, field path and expected type.

``check_model`` validates a parsed document against a pydantic model (the suite file's,
``datasets/suite_schema.py``); ``check_fields`` validates a table of values against a dataclass's
field annotations (an experiment's sections against the stage configs, ``pipelines/experiment.py``).
Both run pydantic in strict mode: a string where a number belongs is an error, not a coercion.
What the message says is built here: pydantic's location tuples become ``variation 'x': field 'y'``.
"""

from __future__ import annotations

import dataclasses
import difflib
import typing
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

import tyro
from pydantic import BaseModel, TypeAdapter, ValidationError


def did_you_mean(key: str, allowed: Iterable[str]) -> str:
    close = difflib.get_close_matches(key, list(allowed), n=1, cutoff=0.6)
    return f"; did you mean {close[0]!r}?" if close else f"; known fields: {sorted(allowed)}"


def _expected(err: dict) -> str:
    kind, msg = err["type"], err["msg"]
    got = err.get("input")
    shown = f"{got!r}" if not isinstance(got, dict | list) else type(got).__name__
    return f"{msg[0].lower() + msg[1:]}, got {shown}" if kind != "missing" else "missing"


def _fields_of(model: type[BaseModel], loc: tuple) -> list[str]:
    """The fields of the (nested) model at ``loc``, for a "did you mean"."""
    for part in loc:
        if isinstance(part, int) or model is None:
            continue
        ann = model.model_fields.get(part)
        if ann is None:
            return []
        tp = ann.annotation
        for arg in (*typing.get_args(tp), tp):
            inner = typing.get_args(arg)[-1] if typing.get_args(arg) else arg
            if isinstance(inner, type) and issubclass(inner, BaseModel):
                model = inner
                break
        else:
            model = None
    return list(model.model_fields) if model is not None else []


def check_model(model: type[BaseModel], doc: Any, where: Callable[[tuple], str], fail: Callable[[str], Exception]):
    """``model.model_validate(doc, strict=True)``, or ``fail(message)`` raised for its first error.

    ``where(loc)`` names a location (``("variations", 3)`` → ``variation 'open_drawer/…'``); the
    message is ``<where>: field <name>: <what is wrong>``.
    """
    try:
        return model.model_validate(doc, strict=True)
    except ValidationError as exc:
        errors = exc.errors()  # a misspelt key also shows as its field missing: name the misspelling
        err = next((e for e in errors if e["type"] == "extra_forbidden"), errors[0])
        loc = tuple(err["loc"])
        parent, name = (loc[:-1], loc[-1]) if loc else ((), "")
        if isinstance(name, int):  # an element of a list: the list is the field
            parent, name = parent[:-1], f"{parent[-1]}[{name}]" if parent else str(name)
        if err["type"] == "extra_forbidden":
            raise fail(f"{where(parent)}: field {name!r}: unknown field"
                       f"{did_you_mean(str(name), _fields_of(model, parent))}") from None
        raise fail(f"{where(parent)}: field {name!r}: {_expected(err)}") from None


def _strict_type(tp):
    """``tp`` as a strict check sees it: a ``Path`` is written as a string."""
    if tp is Path:
        return str
    args = typing.get_args(tp)
    if not args:
        return tp
    origin = typing.get_origin(tp)
    if origin is typing.Annotated:
        return _strict_type(args[0])
    mapped = tuple(_strict_type(a) for a in args)
    if origin in (typing.Union, getattr(__import__("types"), "UnionType", None)):
        return typing.Union[mapped]  # noqa: UP007 - built from a tuple of types
    return origin[mapped] if origin is not tuple else tuple[mapped]


def cli_fields(config: type) -> tuple[str, ...]:
    """The fields of dataclass ``config`` that are command-line settings (not ``tyro.conf.Suppress``ed)."""
    hints = typing.get_type_hints(config, include_extras=True)
    return tuple(f.name for f in dataclasses.fields(config)
                 if tyro.conf.Suppress not in getattr(hints[f.name], "__metadata__", ()))


def check_fields(config: type, values: dict, label: str, fail: Callable[[str], Exception]) -> None:
    """Each of ``values`` checked against dataclass ``config``'s annotation of that field (strictly),
    or ``fail("<label>.<field>: <what is wrong>")`` raised for the first that does not fit. Unknown
    keys are the caller's to refuse (it knows which fields a file may set)."""
    hints = typing.get_type_hints(config, include_extras=True)
    names = {f.name for f in dataclasses.fields(config)}
    for key, value in values.items():
        if key not in names:
            continue
        try:
            TypeAdapter(_strict_type(hints[key])).validate_python(value, strict=True)
        except ValidationError as exc:
            err = exc.errors()[0]
            raise fail(f"{label}.{key}: {_expected(err)} (expected {_type_name(hints[key])})") from None


def _type_name(tp) -> str:
    if typing.get_origin(tp) is typing.Annotated:
        tp = typing.get_args(tp)[0]
    name = getattr(tp, "__name__", None)
    return name if name and not typing.get_args(tp) else str(tp).replace("typing.", "").replace("pathlib.", "")
