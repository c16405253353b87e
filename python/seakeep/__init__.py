"""seakeep: closed-form seakeeping, operability and risk models, from Python.

The same engine, reader and results as the ``seakeep`` command line::

    import seakeep
    doc = seakeep.run("workbooks/short_term_fast_ferry.xlsx")
    print(doc["results"]["roll_rms_deg"], doc["result_info"]["roll_rms_deg"]["unit"])

An input is a path (a workbook ``.xlsx``/``.xlsm``/``.xls``/``.ods`` or a JSON input
document ``.json``) or a dict shaped as a JSON input document (``seakeep.template(kind)``,
or the ``inputs`` of any result document). The result is the JSON v3 document as a dict
(``seakeep.schemas()[0]`` is its JSON Schema).
"""

from __future__ import annotations

import json as _json
import os as _os
import sys as _sys
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Union

from . import _seakeep

__all__ = [
    "run",
    "check",
    "template",
    "models",
    "schemas",
    "to_pandas",
    "InputError",
    "SeakeepError",
    "__version__",
]

__version__: str = _seakeep.version()

Source = Union[str, "_os.PathLike[str]", Mapping[str, Any]]


class SeakeepError(RuntimeError):
    """An internal error of the engine (a fault in the computed results, or an output that
    cannot be written); please report it with the input."""


class InputError(ValueError):
    """The input is invalid. ``problems`` lists every problem found, each a dict with
    ``location`` (``Sheet!C7``, a CSV file and cell, a JSON pointer such as
    ``/sheets/Main/lpp_m``, or ``""`` for the whole input), ``message``, and the raw
    ``sheet``, ``cell`` and ``key`` (``None`` where they do not apply); ``kind`` is the
    kind when it was recognised."""

    def __init__(self, problems: List[Dict[str, Any]], kind: Optional[str] = None):
        self.problems = problems
        self.kind = kind
        lines = [f"{p['location']}: {p['message']}" if p["location"] else p["message"] for p in problems]
        super().__init__(f"{len(problems)} problem(s) in the input:\n  " + "\n  ".join(lines))


def _located(p: Dict[str, Any]) -> Dict[str, Any]:
    sheet, cell, message = p.get("sheet"), p.get("cell"), p.get("message", "")
    if sheet and cell:
        location = f"{sheet}!{cell}"
    elif sheet:
        location = sheet
    elif message.startswith("/") and ": " in message:
        location, message = message.split(": ", 1)
    else:
        location = ""
    return {"location": location, "message": message, "sheet": sheet, "cell": cell, "key": p.get("key")}


def _source(source: Source):
    if isinstance(source, Mapping):
        return _json.dumps(source), False
    if isinstance(source, (str, _os.PathLike)):
        return _os.fspath(source), True
    raise TypeError(f"an input is a path or a dict (a JSON input document), not {type(source).__name__}")


def _side(side_inputs: Optional[Mapping[str, Any]]):
    return [(str(k), _os.fspath(v)) for k, v in (side_inputs or {}).items()]


def _unwrap(status: str, text: str):
    if status == "interrupted":
        raise KeyboardInterrupt("the seakeep run was interrupted")
    if status == "ok":
        return _json.loads(text)
    if status == "invalid":
        doc = _json.loads(text)
        raise InputError([_located(p) for p in doc.get("errors", [])], doc.get("kind"))
    raise SeakeepError(text)


Progress = Union[None, bool, str, Callable[[Dict[str, Any]], Any]]


class _Tqdm:
    """A tqdm bar fed by the engine's progress (created at the first report)."""

    def __init__(self, tqdm):
        self._tqdm = tqdm
        self._bar = None

    def __call__(self, status: Dict[str, Any]) -> None:
        if self._bar is None:
            self._bar = self._tqdm(total=status["total"], unit=f" {status['unit']}", desc="seakeep")
        self._bar.total = status["total"]
        self._bar.n = status["done"]
        self._bar.set_postfix(runs=status["runs"], capsizes=status["capsizes"], refresh=False)
        self._bar.refresh()

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()


def _progress(progress: Progress):
    """The callback for the native run (or None) and a closer for a tqdm bar."""
    if progress is None or progress is False:
        return None, lambda: None
    if callable(progress):
        def report(done, total, unit, runs, capsizes):
            progress({"done": done, "total": total, "unit": unit, "runs": runs, "capsizes": capsizes})
        return report, lambda: None
    if progress is True or progress == "auto":
        try:
            from tqdm.auto import tqdm
        except ImportError:
            if progress is True:
                raise ImportError("progress=True shows a tqdm bar: pip install tqdm") from None
            return None, lambda: None
        if progress == "auto" and not (hasattr(_sys.stderr, "isatty") and _sys.stderr.isatty()):
            return None, lambda: None
        bar = _Tqdm(tqdm)
        return (lambda *s: bar(dict(zip(("done", "total", "unit", "runs", "capsizes"), s)))), bar.close
    raise TypeError("progress is a callable, True (a tqdm bar), 'auto' or None")


def run(
    source: Source,
    side_inputs: Optional[Mapping[str, Any]] = None,
    workbook: Union[str, "_os.PathLike[str]", None] = None,
    progress: Progress = "auto",
) -> Dict[str, Any]:
    """Runs an input and returns its JSON v3 document as a dict.

    ``side_inputs`` names side files as the kind declares them (``{"rao": path}`` for
    operability, ``{"samples": path}`` for capsize risk), as the CLI's ``--rao`` and
    ``--samples``. With ``workbook``, the result workbook is also written there (atomically;
    never over the input).

    ``progress``: while a long kind runs (a roll simulation, a simulated capsize study), a
    callable is called about ten times a second with a dict ``{"done", "total", "unit",
    "runs", "capsizes"}`` when it changed; ``True`` shows a tqdm bar; ``"auto"`` (the
    default) shows one when tqdm is installed and stderr is a terminal; ``None`` shows
    nothing.

    Ctrl-C interrupts the run within a second (``KeyboardInterrupt``): the engine looks
    between realisations and every 65 536 time steps; nothing is written then.

    Raises :class:`InputError` with every problem of an invalid input, and
    :class:`SeakeepError` on an internal error.
    """
    text, is_path = _source(source)
    out = None if workbook is None else _os.fspath(workbook)
    report, close = _progress(progress)
    try:
        return _unwrap(*_seakeep.run(text, is_path, _side(side_inputs), out, report))
    finally:
        close()


def check(
    source: Source,
    side_inputs: Optional[Mapping[str, Any]] = None,
    progress: Progress = "auto",
) -> List[str]:
    """Validates an input and runs its models (without tables or workbook); returns the
    warnings. Raises :class:`InputError` as :func:`run`; ``progress`` and Ctrl-C as
    :func:`run`."""
    text, is_path = _source(source)
    report, close = _progress(progress)
    try:
        return _unwrap(*_seakeep.check(text, is_path, _side(side_inputs), report))
    finally:
        close()


def template(kind: str) -> Dict[str, Any]:
    """The example input of a kind (``short-term``, ``long-term-vbm``, ``availability``,
    ``operability``, ``capsize-risk``, ``roll-simulation``) as a JSON input document dict, ready to edit and
    :func:`run`. Raises :class:`InputError` for an unknown kind."""
    return _unwrap(*_seakeep.template(str(kind)))


def models() -> List[Dict[str, Any]]:
    """Every kind with its models, input keys, result keys and side inputs."""
    return _json.loads(_seakeep.models())["kinds"]


def schemas() -> tuple:
    """The JSON Schemas (draft 2020-12) of the result document and of the input document."""
    result, input_ = _seakeep.schemas()
    return _json.loads(result), _json.loads(input_)


def to_pandas(doc: Union[Mapping[str, Any], Sequence[Mapping[str, Any]]], table: Optional[str] = None):
    """A result document as a pandas DataFrame, with the units and descriptions in ``attrs``.

    - ``to_pandas(doc, "rao")``: the table ``doc["tables"]["rao"]``, its columns named as in
      the document (``name [unit]`` in the workbook); ``df.attrs["units"]`` and
      ``df.attrs["descriptions"]`` map each column to its unit and meaning.
    - ``to_pandas(doc)``: the scalar results as a one-row frame (columns = result keys, in the
      kind's order), ``attrs["units"]`` and ``attrs["descriptions"]`` from ``result_info``.
    - ``to_pandas([doc1, doc2, ...])``: the results of several documents of one kind (a sweep),
      one row each.

    Needs pandas (``pip install "seakeep[pandas]"``)."""
    try:
        import pandas as pd
    except ImportError as e:  # pragma: no cover - the message is the point
        raise ImportError("seakeep.to_pandas needs pandas: pip install pandas") from e
    if table is None:
        docs = [doc] if isinstance(doc, Mapping) else list(doc)
        if not docs:
            raise ValueError("to_pandas needs at least one result document")
        kinds = {d.get("kind") for d in docs}
        if len(kinds) != 1:
            raise ValueError(f"the documents are of different kinds: {sorted(map(str, kinds))}")
        info = docs[0].get("result_info", {})
        df = pd.DataFrame([d.get("results", {}) for d in docs], columns=list(info))
        df.attrs["units"] = {k: v.get("unit", "") for k, v in info.items()}
        df.attrs["descriptions"] = {k: v.get("description", "") for k, v in info.items()}
        df.attrs["kind"] = docs[0].get("kind")
        return df
    if not isinstance(doc, Mapping):
        raise TypeError("to_pandas(doc, table) takes one result document")
    tables = doc.get("tables", {})
    if table not in tables:
        raise KeyError(f"no table '{table}' in the document; its tables are {', '.join(tables)}")
    t = tables[table]
    df = pd.DataFrame(t["rows"], columns=t["columns"])
    df.attrs["units"] = dict(t.get("units", {}))
    df.attrs["descriptions"] = dict(t.get("descriptions", {}))
    df.attrs["table"] = table
    return df
