"""Shared pieces of the ``flightdyn`` command line: errors, output, loading targets.

Every command module imports these from here (and never from :mod:`flightdyn.cli`, which
imports the command modules), so the command modules form no import cycle with the root.
A user's mistake prints one paragraph on stderr (``error: ...``) and exits non-zero: 2 for
usage errors (options, argument values), 1 for a bad input file; never a traceback.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import re
import warnings
from pathlib import Path

import click

from ..errors import FlightdynError, InputError
from .output import announce_written, console

__all__ = ["UserFileError", "UsageProblem",
           "check_finite", "check_output", "write_output", "write_text_output", "note_input",
           "safe_name", "styled", "bold_head", "json_text"]

class UserFileError(click.ClickException):
    """A problem in a user's input file: exit status 1, one paragraph."""

    exit_code = 1

    def show(self, file=None) -> None:  # noqa: D401 - click API
        click.echo(f"error: {self.format_message()}", err=True)


class UsageProblem(click.UsageError):
    """A bad argument value: exit status 2, one paragraph (no usage dump)."""

    def show(self, file=None) -> None:  # noqa: D401 - click API
        click.echo(f"error: {self.format_message()}", err=True)


class SafeGroup(click.Group):
    """The root group: whatever escapes a command becomes one paragraph on stderr, never a
    traceback (FLIGHTDYN_TRACEBACK=1 shows it, for a bug report). A flightdyn error or a
    file-system error is exit 1 (a resource limit is exit 2: it is the request's size), an
    error of flightdyn itself exit 1, saying so."""

    def make_context(self, info_name, args, parent=None, **extra):
        try:
            return super().make_context(info_name, args, parent=parent, **extra)
        except click.UsageError as exc:
            raise _one_paragraph(exc) from None

    def invoke(self, ctx: click.Context):
        try:
            with warnings.catch_warnings():  # numpy's overflow warnings: the output guard
                warnings.simplefilter("ignore", RuntimeWarning)  # says what overflowed
                return super().invoke(ctx)
        except click.UsageError as exc:  # a sub-command's option values, parsed by click
            raise _one_paragraph(exc) from None
        except (click.exceptions.ClickException, click.exceptions.Exit,
                click.exceptions.Abort, KeyboardInterrupt):
            raise
        except Exception as exc:  # noqa: BLE001 - the net under every command
            if os.environ.get("FLIGHTDYN_TRACEBACK"):
                raise
            raise _as_click_error(exc) from None


def _one_paragraph(exc: click.UsageError) -> click.UsageError:
    """click's usage error (usage line, hint, 'Error: ...') as one 'error: ...' paragraph."""
    if isinstance(exc, UsageProblem):
        return exc
    hint = f" (see '{exc.ctx.command_path} -h')" if exc.ctx is not None else ""
    return UsageProblem(exc.format_message() + hint)


def _as_click_error(exc: BaseException) -> click.ClickException:
    from ..limits import LimitError
    if isinstance(exc, LimitError):
        return UsageProblem(str(exc))
    if isinstance(exc, FlightdynError):
        return UserFileError(str(exc))
    if isinstance(exc, MemoryError):
        return UserFileError("out of memory: the request is too large for this machine; make "
                             "it smaller (fewer points, a shorter time, a larger step) or "
                             "lower FLIGHTDYN_MAX_MEMORY so that it is refused before it "
                             "starts (docs/limits.md)")
    if isinstance(exc, OSError):
        where = f"{exc.filename}: " if getattr(exc, "filename", None) else ""
        return UserFileError(f"{where}{exc.strerror or exc}")
    if isinstance(exc, RecursionError):
        return UserFileError("the input is nested too deeply to be read")
    return UserFileError(f"internal error of flightdyn ({type(exc).__name__}: {exc}); please "
                         "report it with the command line (FLIGHTDYN_TRACEBACK=1 shows the "
                         "traceback)")


def _fail(exc: Exception, *, usage: bool = False):
    msg = str(exc)
    if usage:
        raise UsageProblem(msg)
    raise UserFileError(msg)


def fail_option(exc: Exception, flags: dict[str, str]):
    """A usage error from a library error whose field is an option's value: '--points: ...'
    instead of "field 'n_points': ..." (flags: field -> option name)."""
    field = getattr(exc, "field", None)
    if isinstance(exc, InputError) and field in flags and not exc.file:
        raise UsageProblem(f"{flags[field]}: {exc.message}") from None
    raise UsageProblem(str(exc)) from None


def option_value(text: str, dim, flag: str, kind: str | None = None) -> float:
    """An option's value with units ('35000 ft') in SI; a usage error naming the option.
    With ``kind``, also within the range of :data:`flightdyn.validation.RANGES`."""
    from ..units import parse_value
    try:
        value = parse_value(text, dim, field=flag)
        return value if kind is None else option_in_range(value, kind, flag)
    except InputError as exc:
        raise UsageProblem(f"{flag}: {exc.message}") from None


def option_in_range(value: float, kind: str, flag: str) -> float:
    """``value`` [SI] of option ``flag`` checked against the range of ``kind``
    (:mod:`flightdyn.validation`): a usage error naming the option and the range."""
    from ..validation import check
    try:
        return check(kind, value, field=flag)
    except InputError as exc:
        raise UsageProblem(f"{flag}: {exc.message}") from None


# --- the output guard: no non-finite number reaches the user ---------------------------------


def _key_path(path: tuple) -> str:
    out = ""
    for k in path:
        out += f"[{k}]" if isinstance(k, int) else (f".{k}" if out else str(k))
    return out or "(the result)"


def _first_nonfinite(doc, path: tuple = ()):
    """(key path, value) of the first NaN or infinity in a JSON-like document, or None."""
    if isinstance(doc, bool) or doc is None or isinstance(doc, (str, int)):
        return None
    if isinstance(doc, float):
        return None if math.isfinite(doc) else (path, doc)
    if isinstance(doc, complex):
        return None if math.isfinite(doc.real) and math.isfinite(doc.imag) else (path, doc)
    if isinstance(doc, dict):
        for k, v in doc.items():
            hit = _first_nonfinite(v, path + (k,))
            if hit:
                return hit
        return None
    if isinstance(doc, (list, tuple)):
        for i, v in enumerate(doc):
            hit = _first_nonfinite(v, path + (i,))
            if hit:
                return hit
        return None
    try:  # numpy arrays and scalars
        import numpy as np
        a = np.asarray(doc)
        if a.dtype.kind in "fc":
            bad = ~np.isfinite(a)
            if bad.any():
                idx = tuple(int(i) for i in np.argwhere(bad)[0])
                return path + idx, a[idx].item()
        elif a.dtype == object:
            return _first_nonfinite(a.tolist(), path)
    except (TypeError, ValueError):
        pass
    return None


def check_finite(doc, what: str = "the result") -> None:
    """Refuse a result that holds NaN or infinity (exit 1), naming its key path: a result that
    overflowed is an error, never printed. Quantities that are legitimately unbounded (the
    time to double of a stable mode, the period of a real root ...) are None in a document:
    JSON null, '-' in text."""
    hit = _first_nonfinite(doc)
    if hit:
        path, value = hit
        raise UserFileError(f"{what} is not finite: {_key_path(path)} = {value} (the "
                            "computation overflowed or has no solution for these inputs; "
                            "nothing is shown)")


def _json_out(doc, *, compact: bool = False) -> None:
    """One JSON document on stdout (NaN and infinity are refused, never printed)."""
    check_finite(doc)
    if compact:  # long time histories: one line, no padding
        click.echo(json.dumps(doc, separators=(",", ":"), allow_nan=False))
    else:
        click.echo(json.dumps(doc, indent=2, allow_nan=False))


def json_text(doc) -> str:
    """The indented JSON text of ``doc`` (checked finite) for a file."""
    check_finite(doc)
    return json.dumps(doc, indent=2, allow_nan=False)


def _console():
    """The console of the text output (:func:`flightdyn.cli.output.console`: rich's layout on
    a terminal, the plain uncut layout when piped or with ``--plain``)."""
    return console()


def styled(*parts):
    """A line of text from plain strings and (text, style) pairs: styled(("r22", "bold"),
    ": hover"); no string is read as markup."""
    from rich.text import Text
    return Text.assemble(*parts)


def bold_head(label: str, rest: str = ""):
    """'LABEL' in bold followed by plain ``rest`` (the first line of most commands)."""
    return styled((str(label), "bold"), str(rest))


# --- output files: one helper for every file a command writes ----------------------------------

_INPUTS_KEY = "flightdyn.inputs"
_OUTPUTS_KEY = "flightdyn.outputs"


def _registry(key: str) -> list | None:
    ctx = click.get_current_context(silent=True)
    if ctx is None:
        return None
    return ctx.find_root().meta.setdefault(key, [])


def note_input(path) -> None:
    """Record a file the command reads: no output of the same command may overwrite it."""
    reg = _registry(_INPUTS_KEY)
    if reg is None or path is None:
        return
    p = Path(os.fspath(path))
    if p.is_file():
        reg.append(p)


def _same_file(a: Path, b: Path) -> bool:
    try:
        if a.resolve() == b.resolve():
            return True
    except (OSError, RuntimeError):
        pass
    try:
        return a.exists() and b.exists() and os.path.samefile(a, b)
    except OSError:
        return False


def check_output(path, *, what: str = "output", root=None) -> Path:
    """The rules for a file a command writes (docs/limits.md): not one of its inputs (same
    resolved path or same inode), not a folder, in a folder that exists (a missing folder is
    refused, named; it is not created), inside ``root`` when the command writes into a
    folder of its own, and not already written by this command. Usage error otherwise."""
    p = Path(os.fspath(path))
    if not str(path).strip():
        raise UsageProblem(f"the {what} file name is empty")
    for inp in _registry(_INPUTS_KEY) or []:
        if _same_file(p, inp):
            raise UsageProblem(f"{path}: the {what} would overwrite the input file {inp} of "
                               "this command; choose another file name")
    if p.is_dir():
        raise UsageProblem(f"{path}: the {what} must be a file name, this is a folder")
    folder = p.parent
    if not folder.is_dir():
        raise UsageProblem(f"{path}: the folder '{folder}' does not exist; create it first "
                           "(flightdyn does not create folders for an output file)")
    if root is not None:
        r = Path(os.fspath(root)).resolve()
        if not (p.resolve() == r or r in p.resolve().parents):
            raise UsageProblem(f"{path}: the {what} would be written outside the folder "
                               f"'{root}'")
    for done in _registry(_OUTPUTS_KEY) or []:
        if _same_file(p, done):
            raise UsageProblem(f"{path}: this command already writes another output to this "
                               "file; give each output its own file name")
    return p


def write_output(path, writer, *, what: str = "output", root=None) -> Path:
    """Write one output file by ``writer(path)`` under the rules of :func:`check_output`;
    a failed write (disk full, permission, ...) is one paragraph, exit 1, and a file the
    write created is removed. Every command writes every file through here, so this is the
    one place that says ``wrote PATH`` on stderr (once a file). Returns the path written."""
    p = check_output(path, what=what, root=root)
    existed = p.exists()
    try:
        writer(p)
    except OSError as exc:
        if not existed:
            with contextlib.suppress(OSError):
                if p.is_file():
                    p.unlink()
        reason = exc.strerror or str(exc)
        raise UserFileError(f"{path}: cannot write the {what}: {reason}") from None
    except (FlightdynError, ValueError) as exc:
        msg = exc.message if isinstance(exc, InputError) else str(exc)
        raise UsageProblem(f"{path}: cannot write the {what}: {msg}") from None
    reg = _registry(_OUTPUTS_KEY)
    if reg is not None:
        reg.append(p)
    announce_written(path)
    return p


def write_text_output(path, text: str, *, what: str = "output", root=None) -> Path:
    """Write ``text`` (UTF-8) to ``path`` under the output rules."""
    return write_output(path, lambda p: _write_text(p, text), what=what, root=root)


def _write_text(p: Path, text: str) -> None:
    with open(p, "w", encoding="utf-8", newline="") as fh:
        fh.write(text)
        fh.flush()


def safe_name(text: str) -> str:
    """A file-name stem made from a target name: its last path component, without the
    extension, letters, digits, '-', '_' and '.' only, never starting with a dot (so that
    'demo --aircraft ../p.toml' writes 'p-...' inside its folder)."""
    stem = Path(str(text).replace("\\", "/")).name
    if Path(stem).suffix.lower() in (".toml", ".m"):
        stem = Path(stem).stem
    stem = re.sub(r"[^A-Za-z0-9_.-]", "_", stem).lstrip(".")
    return stem or "target"


def _write_outputs(result, plot: str | None, csv_path: str | None, plot_function) -> None:
    """Write a result's plot (by extension) and CSV file under the output rules."""
    if plot:
        write_output(plot, lambda p: plot_function(result, p), what="plot")
    if csv_path:
        write_output(csv_path, result.to_csv, what="CSV file")


#: The command line's names (docs/cli.md) -> the library's: ``--derivatives catalogue`` is
#: the given set, ``--axis coupled`` a .m file read as one model of every axis.
_LIBRARY_NAMES = {"method": {"catalogue": "published"}, "axis": {"coupled": "model"}}


def cli_name(kind: str, value: str | None) -> str | None:
    """The command line's word for a library value (the inverse of ``_LIBRARY_NAMES``):
    what the JSON and the text say, so that they use the flags' vocabulary."""
    back = {lib: cli for cli, lib in _LIBRARY_NAMES[kind].items()}
    return back.get(value, value)


#: Where :func:`flightdyn.cli.jsbsim.jsbsim_options` leaves a JSBSim TARGET's parsed flags
#: (root context ``meta``); :func:`_load` passes them to the library.
META_KEY = "flightdyn.jsbsim"


def _jsbsim_options():
    ctx = click.get_current_context(silent=True)
    return None if ctx is None else ctx.find_root().meta.get(META_KEY)


def _load(target: str, axis: str | None = None, **opts):
    from .. import catalog
    from ..targets import load_target
    note_input(target)
    jsb = _jsbsim_options()
    if jsb is not None:
        opts["jsbsim"] = jsb
    axis = _LIBRARY_NAMES["axis"].get(axis, axis)
    if opts.get("method") is not None:
        opts["method"] = _LIBRARY_NAMES["method"].get(opts["method"], opts["method"])
    try:
        return load_target(target, axis=axis, **opts)
    except catalog.UnknownAircraftError as exc:
        _fail(exc, usage=True)
    except (FlightdynError, ValueError, OSError) as exc:
        _fail(exc)


def _fmt(x, spec=".4g") -> str:
    if x is None:
        return "-"
    if isinstance(x, complex):
        if x.imag == 0:
            return format(x.real, spec)
        return f"{x.real:{spec}} ± {abs(x.imag):{spec}}j"
    return format(x, spec)


def _target_models(target, pitch_gravity, kinematics, lateral_state, model_axis,
                   deriv_method=None):
    return _load(target, axis=model_axis, method=deriv_method, pitch_gravity=pitch_gravity,
                 kinematics=kinematics, state=lateral_state)


def _method_line(tgt) -> str | None:
    """What the user must be told about where the derivatives came from."""
    if tgt.method == "first-principles":
        return ("derivatives: estimated from the geometry by the first-principles method "
                "(course chapter 5, quasi-steady; longitudinal only) -- "
                "'flightdyn derivatives' shows each input's origin")
    if tgt.method == "jsbsim" and tgt.linearization is not None:
        lin = tgt.linearization
        c = lin.coupling
        return (f"models: JSBSim's FDM trimmed by JSBSim and linearised ({lin.method}); FCS "
                f"{lin.fcs}; decoupled forms neglect coupling blocks of relative size "
                f"A lon<-lat {c['A_lon_lat']:.2g}, lat<-lon {c['A_lat_lon']:.2g}, B "
                f"{max(c['B_lon_lat'], c['B_lat_lon']):.2g} ('flightdyn derivatives TARGET --json' shows the trim)")
    if tgt.method == "datcom":
        return ("derivatives: estimated from the geometry by DATCOM methods (course chapters "
                "6-7) -- 'flightdyn derivatives --derivatives datcom' shows each one's method")
    return None


