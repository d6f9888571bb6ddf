"""One reader for the results files, as :func:`hydro_env.yaml_files.read_yaml` is for YAML.

The files the tools write and read back, ``metrics.csv`` (hydro-bench), ``evaluation.csv``,
``evaluation_preferences.csv`` and ``curve.csv`` (hydro-train's and the reference runs'),
and ``about.yaml`` (a reference algorithm's description), are read by :func:`read_rows` and
:func:`read_about` only. Every report and tool that reads them (the reference report,
``seed_report``, ``headline``, ``mpc_runs``, ``reference_runs``) goes through here, so a
new one inherits the checks:

- the work is bounded before it is done: at most :data:`MAX_BYTES` bytes (checked before
  the file is opened), :data:`MAX_ROWS` rows and :data:`MAX_FIELD` characters a field;
- UTF-8 text, with a byte-order mark at its start allowed (spreadsheets write one); any
  other byte that is not UTF-8 is refused with its line;
- the header holds the file's required columns (:data:`SCHEMAS`), each row as many
  fields as the header;
- every number column a finite number, the costs, terms and errors non-negative, the
  preference in [0, 1], ``seed`` a whole number.

Any departure is one ``ValueError`` naming the file and the line, which the command
boundary prints in one line (:mod:`hydro_env.benchmark.command`).
"""

from __future__ import annotations

import csv
import math
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from hydro_env.metrics import CONSTRAINT_BUDGETS, METRIC_NAMES, budget_column

__all__ = ["MAX_BYTES", "MAX_FIELD", "MAX_ROWS", "SCHEMAS", "Schema", "read_about",
           "read_rows", "schema_of"]

#: The largest results file read (hydro-bench's metrics.csv of the whole ladder on every
#: suite is under 5 MB)
MAX_BYTES = 64 * 2**20
#: The most rows read from one file (the largest stored, a seed's evaluation of
#: every preference, has a few thousand)
MAX_ROWS = 100_000
#: The longest field (a scenario or policy name, a number, a path)
MAX_FIELD = 4096


@dataclass(frozen=True)
class Schema:
    """The columns of one kind of results file."""

    #: what the file is, for messages
    kind: str
    #: columns every file of the kind has
    required: tuple[str, ...]
    #: columns read as text (the rest present in :data:`NUMBERS` are numbers)
    text: tuple[str, ...] = ()


#: The columns read as numbers wherever they appear, and their range: non-negative (the
#: episode metrics are costs, terms, RMS errors, rates and fractions), the preference in
#: [0, 1], the seed and the steps whole numbers
NONNEGATIVE = (*METRIC_NAMES, "steps", "training_time_s", "wall_time_s", "multiplier")
UNIT = ("preference", *(budget_column(b) for b in CONSTRAINT_BUDGETS))
WHOLE = ("seed", "steps", "final")

#: The curve.csv columns an outside group's files may leave empty (NaN)
_CURVE = ("steps", "training_time_s", "total_cost", "velocity_term", "force_term")
_EPISODE = ("scenario", "seed", "total_cost", "velocity_term", "force_term",
            "velocity_rmse_mm_s", "constraint_rate")

#: The files, by name
SCHEMAS: dict[str, Schema] = {
    "curve.csv": Schema("a learning curve", _CURVE),
    "evaluation.csv": Schema("an evaluation", ("suite", *_EPISODE), ("suite", "scenario")),
    "evaluation_preferences.csv": Schema("an evaluation at each preference",
                                         ("suite", "preference", *_EPISODE),
                                         ("suite", "scenario")),
    "metrics.csv": Schema("a hydro-bench metrics file", ("policy", "scenario", "seed"),
                          ("policy", "scenario", "suite", "group")),
    # mpc_runs' stored evaluations (configs/mpc_<suite>.csv, beside their .yaml summary)
    "runs.csv": Schema("a stored evaluation's episodes",
                       ("policy", "preference", "scenario", "seed", "total_cost"),
                       ("policy", "scenario")),
}


def schema_of(path: Path) -> Schema:
    """The schema of a results file, by its name (a copy named otherwise: by its suffix
    after the last ``_`` or ``.``); an unknown name is a ValueError naming the known ones."""
    name = Path(path).name
    if name in SCHEMAS:
        return SCHEMAS[name]
    for known, schema in SCHEMAS.items():
        if name.endswith(known.split(".")[0].split("_")[-1] + ".csv"):
            return schema
    raise ValueError(f"{path}: not a results file the tools read ({', '.join(SCHEMAS)})")


def _lines(path: Path) -> Iterator[str]:
    """The file's text lines; a byte that is not UTF-8 is a ValueError with its line."""
    with path.open("rb") as fh:
        for number, raw in enumerate(fh, start=1):
            if number == 1 and raw.startswith(b"\xef\xbb\xbf"):
                raw = raw[3:]
            try:
                yield raw.decode("utf-8")
            except UnicodeDecodeError as exc:
                raise ValueError(f"{path}: line {number}: not UTF-8 text (byte {exc.start} "
                                 f"of the line)") from None


def _value(path: Path, line: int, key: str, text: str, may_be_empty: bool) -> float:
    if text == "" and may_be_empty:
        return math.nan
    try:
        value = float(text)
    except ValueError:
        raise ValueError(f"{path}: line {line}: {key} is not a number: {text[:40]!r}") from None
    if not math.isfinite(value):
        raise ValueError(f"{path}: line {line}: {key} must be a finite number, got {text[:40]!r}")
    if key in NONNEGATIVE and value < 0:
        raise ValueError(f"{path}: line {line}: {key} must not be negative, got {text[:40]!r}")
    if key in UNIT and not 0.0 <= value <= 1.0:
        raise ValueError(f"{path}: line {line}: {key} must be in [0, 1], got {text[:40]!r}")
    if key in WHOLE and value != int(value):
        raise ValueError(f"{path}: line {line}: {key} must be a whole number, got {text[:40]!r}")
    return value


def read_rows(path: str | Path, schema: Schema | None = None, *,
              required: tuple[str, ...] = ()) -> list[dict[str, Any]]:
    """The rows of a results file, checked (module docstring): each a mapping of its
    columns, the text columns as ``str``, ``seed`` (and the other whole-number columns) as
    ``int``, every other column as a float.

    Args:
        path: the file.
        schema: its kind (default: by its name, :func:`schema_of`).
        required: columns this reader needs beyond the schema's.
    """
    path = Path(path)
    schema = schema_of(path) if schema is None else schema
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such results file")
    if path.stat().st_size > MAX_BYTES:
        raise ValueError(f"{path}: {path.stat().st_size} bytes, more than a results file "
                         f"({MAX_BYTES // 2**20} MB); not read")
    previous = csv.field_size_limit(MAX_FIELD)
    try:
        return _rows(path, schema, (*schema.required, *required))
    finally:
        csv.field_size_limit(previous)


def _rows(path: Path, schema: Schema, required: tuple[str, ...]) -> list[dict[str, Any]]:
    reader = csv.reader(_lines(path))
    try:
        header = next(reader, None)
        if header is None:
            raise ValueError(f"{path}: empty, not {schema.kind}")
        missing = [k for k in dict.fromkeys(required) if k not in header]
        if missing or len(set(header)) != len(header):
            why = f"lacks the column(s) {missing}" if missing else "names a column twice"
            raise ValueError(f"{path}: {why} ({schema.kind} has {', '.join(schema.required)})")
        rows: list[dict[str, Any]] = []
        for fields in reader:
            line = reader.line_num
            if not fields:
                continue
            if len(fields) != len(header):
                raise ValueError(f"{path}: line {line}: {len(fields)} fields, the header has "
                                 f"{len(header)}")
            if len(rows) >= MAX_ROWS:
                raise ValueError(f"{path}: more than {MAX_ROWS} rows; not read")
            row: dict[str, Any] = {}
            for key, text in zip(header, fields, strict=True):
                if key in schema.text:
                    row[key] = text
                    continue
                value = _value(path, line, key, text.strip(), key not in required)
                row[key] = int(value) if key in WHOLE and not math.isnan(value) else value
            rows.append(row)
    except csv.Error as exc:
        raise ValueError(f"{path}: line {reader.line_num}: {exc}") from None
    return rows


def read_about(path: str | Path) -> dict[str, Any]:
    """An ``about.yaml`` (a reference algorithm's recipe, budget, command, date, machine):
    a mapping, read by :func:`hydro_env.yaml_files.read_yaml` (bounded, strict)."""
    from hydro_env.yaml_files import read_yaml

    data = read_yaml(path)
    if not isinstance(data, dict):
        raise ValueError(f"{path}: expected a mapping (an algorithm's description), got "
                         f"{type(data).__name__}")
    return data
