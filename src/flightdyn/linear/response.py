"""Time responses of linear models: analytical (modal series), numerical, compared.

The state equation x' = A x + B u (AERO0003 summary eq. 3.4) has the general
solution (summary eq. 3.11; M. V. Cook, *Flight Dynamics Principles*, 2nd ed.,
Elsevier 2007, chapter 5, eqs. 5.97-5.98 for a constant input)

    x(t) = e^{At} x(0) + integral_0^t e^{A(t - tau)} B u(tau) dtau.

The response is evaluated for the course's elementary inputs (step, ramp,
ramp-then-hold, impulse, free motion; :mod:`.signals`) in two independent ways
and compared; this module holds the named results and the public entry point
:func:`response`, and re-exports the solvers:

*Analytical* (:func:`analytic_solution`, in :mod:`.analytic`)
    The modal series solution (summary eqs. 3.16-3.17, 3.22-3.36): with
    A = V diag(lambda) V^-1, c = V^-1 x(0) and d = V^-1 B m a, every mode
    contributes v_i (c_i e^{lambda_i t} + d_i g(lambda_i, t)) where g is the
    modal kernel of the input.  The kernels are written with the functions
    phi_1(z) = (e^z - 1)/z and phi_2(z) = (e^z - 1 - z)/z^2, evaluated stably
    for small |z| (series), so a zero root -- the heading state psi of the
    lateral model -- gives the exact limits t and t^2/2 instead of 0/0.  When
    the eigenvector matrix is ill-conditioned or does not reproduce A
    (repeated, defective or nearly defective roots), the exact
    augmented-matrix exponential (C. F. Van Loan, "Computing integrals
    involving the matrix exponential", IEEE TAC 23(3), 1978) is used instead
    and the result says so in ``method`` and ``notes``.

*Numerical* (:func:`numerical_solution`, in :mod:`.numerical`)
    ``scipy.integrate.solve_ivp`` (RK45, RK23, DOP853, Radau, BDF, LSODA) with
    dense ``t_eval``, or the exact discrete recursion 'zoh'
    (x_{k+1} = Phi x_k + Gamma0 u_k + Gamma1 (u_{k+1} - u_k)/h from the
    augmented exponential; exact for every input here because each is affine
    between grid points and the ramp-hold kink is a segment boundary).

Design choices (recorded here as DESIGN.md asks):

* Complex arithmetic is avoided in the output: the complex eigenvectors of a
  conjugate pair are replaced by their real and imaginary parts, so the modal
  sum is a single real matrix product X = W Y (W the real eigenbasis) and is
  real by construction.  The alternative -- a complex sum whose imaginary
  part is checked and dropped -- costs about twice as much and is equivalent
  for a real A (whose eigenvalues :class:`ModalBasis` checks come in
  conjugate pairs).  Only one member of each pair is evaluated.
* The modal solution on N time points is one vectorised evaluation per mode
  (no loop over time); the matrix-exponential fallback on a uniform grid uses
  a two-level factorisation e^{M(t_b + j h)} = e^{M j h} e^{M t_b} with
  sqrt(N) exponentials of each kind, so no error accumulates along the grid.
* The ramp-then-hold response equals ramp(t) - ramp(t - t0) (superposition,
  summary eq. 3.31); it is evaluated as the equivalent two-segment form
  x(t) = e^{A(t - t0)} x(t0) + step response from t0, which avoids the
  cancellation of two large ramp responses when t >> t0.
* The default conditioning limit on the eigenvector matrix is 1e6, not 1e8:
  the modal sum loses about cond(V) * eps, i.e. 2e-10 at 1e6 but 2e-8 at 1e8,
  and a defective 2x2 Jordan block typically yields cond(V) between 1e7 and
  1e8, so a limit of 1e8 would let half of them through.  A second test
  (reconstruction of A from V, lambda to 1e-11) catches the rest.

Everything is SI and radians; the public entry point is :func:`response`,
which takes a :class:`~flightdyn.linear.statespace.StateSpace`.
"""

from __future__ import annotations

import enum
import math
import weakref
from typing import Any, Mapping

import numpy as np

from .. import limits
from ..errors import FlightdynError, InputError, ModelError
from ..options import parse_option
from ..progress import Progress, check_progress
from ..units import DIMENSIONLESS, TIME, Dimension, parse_quantity
from .analytic import (MODAL_COND_LIMIT, MODAL_RECONSTRUCTION_RTOL, AnalyticMethod,
                       ModalBasis, analytic_checked, analytic_solution, matrix_exponential_solution,
                       modal_solution, phi1, phi2)
from .numerical import (DEFAULT_ATOL, DEFAULT_RTOL, IntegrationError, NumericalMethod,
                        numerical_solution)
from .signals import InputKind, Solution, _check_ramp_time, _uniform_step, input_signal
from .modes import ModeName, eigen_analysis
from .results import (SMALL_ANGLE_LIMIT, SMALL_SPEED_FRACTION, Comparison, ResponseRequest,
                      ResponseResult, TimeHistory, compare, small_perturbation_warnings)
from .statespace import StateSpace

__all__ = [
    "InputKind", "ResponseMethod", "AnalyticMethod", "NumericalMethod",
    "IntegrationError",
    "phi1", "phi2", "input_signal",
    "ModalBasis", "Solution", "analytic_solution", "modal_solution",
    "matrix_exponential_solution", "numerical_solution",
    "TimeHistory", "Comparison", "ResponseResult", "ResponseRequest", "compare", "response",
    "check_request_size", "request_memory",
    "signal_value", "fast_window", "zoom_response", "small_perturbation_warnings",
    "SMALL_ANGLE_LIMIT", "SMALL_SPEED_FRACTION", "FAST_MODES",
    "MODAL_COND_LIMIT", "MODAL_RECONSTRUCTION_RTOL", "DEFAULT_RTOL", "DEFAULT_ATOL",
    "default_span",
]


def default_span(axis: str) -> float:
    """The default response span [s] of a model by its axis: 350 s for a lateral model and
    700 s for any other, the spans of the course's chapter-4 assignment (cases 4.1-4.5 in
    :data:`flightdyn.assignment.CHAPTER4_CASES`: the phugoid and the spiral need minutes). One source
    for ``flightdyn response``, ``flightdyn demo`` and the report."""
    return 350.0 if axis == "lateral" else 700.0


class ResponseMethod(enum.Enum):
    """Which solutions :func:`response` computes."""

    ANALYTIC = "analytic"
    NUMERICAL = "numerical"
    BOTH = "both"




# ----------------------------------------------------------------------------
# Public layer: signal values with units, inputs, initial state, grid
# ----------------------------------------------------------------------------

def _unit_dimension(unit: str) -> Dimension | None:
    """Dimension of an SI unit string such as 'rad', 'rad/s', 'm/s', 'N' (None for '-')."""
    if unit in ("", "-"):
        return None
    try:
        return parse_quantity("1 " + unit).dimension
    except InputError:
        return None


def signal_value(value: Any, unit: str, *, field: str, kind: InputKind | None = None) -> float:
    """A signal's value in its SI ``unit``: a number (SI) or a string with units.

    ``'2 deg'`` for a signal in rad, ``'1 m/s'``, ``'2 deg/s'``, ``'1000 N'``, or a bare
    number in SI. For a ramp the value is a slope (``'1 deg/s'``, or ``'1 deg'`` read as
    per second); for an impulse an area (``'1 deg s'``, or ``'1 deg'``).
    """
    if isinstance(value, str):
        try:
            q = parse_quantity(value)
        except InputError as exc:
            raise InputError(exc.message, field=field) from None
        base = _unit_dimension(unit)
        ok = {DIMENSIONLESS}
        if base is not None:
            ok.add(base)
            if kind is InputKind.RAMP:
                ok.add(base / TIME)
            elif kind is InputKind.IMPULSE:
                ok.add(base * TIME)
        if q.is_mach or q.dimension not in ok:
            what = {"rad": "an angle such as '2 deg'", "rad/s": "a rate such as '2 deg/s'",
                    "m/s": "a speed such as '1 m/s'", "N": "a force such as '1000 N'"}.get(
                        unit, f"a value in {unit}" if base is not None else "a bare number")
            raise InputError(f"{field} '{value}' does not fit a signal in [{unit}]; give "
                             f"{what}, or a bare number in SI", field=field)
        number = q.value
    else:
        try:
            number = float(value)
        except (TypeError, ValueError):
            raise InputError(f"{field} must be a number (SI) or a string with units, got "
                             f"{value!r}", field=field) from None
    if not math.isfinite(number):
        raise InputError(f"{field} must be finite, got {value!r}", field=field)
    return number


def _input_vector(model: StateSpace, input: Any, amplitude: Any, kind: InputKind
                  ) -> tuple[np.ndarray, float, tuple[tuple[str, float], ...], str | None, str]:
    """(b, core amplitude, (name, amplitude) pairs, label, unit) of the requested input.

    One input: b its column of B and the amplitude as given; several
    ({name: amplitude}): b = B m, amplitude 1, so the modal pass is one
    superposition (AERO0003 summary eq. 3.23 with d = V^-1 B m).
    """
    if input is None:
        if kind is not InputKind.FREE:
            raise ModelError(f"kind '{kind.value}' needs an input; this model's inputs are: "
                             + ", ".join(model.inputs))
        if amplitude is not None:
            raise InputError("an amplitude needs an input", field="amplitude")
        return np.zeros(model.n_states), 0.0, (), None, "-"
    if isinstance(input, str):
        mapping = {input: 1.0 if amplitude is None else amplitude}
    elif isinstance(input, Mapping):
        if amplitude is not None:
            raise InputError("give the amplitudes in the input mapping {name: amplitude}, "
                             "not also as amplitude", field="amplitude")
        mapping = dict(input)
        if not mapping:
            raise InputError("the input mapping is empty; name at least one input",
                             field="input")
    else:
        raise InputError(f"input must be a name or a mapping {{name: amplitude}}, got "
                         f"{type(input).__name__}", field="input")
    pairs: list[tuple[str, float]] = []
    cols: list[int] = []
    for name, amp in mapping.items():
        j = model.input_index(str(name))
        if j in cols:
            raise InputError(f"input '{model.inputs[j]}' is named twice", field="input")
        a = signal_value(amp, model.input_units[j], field=f"amplitude of {model.inputs[j]}",
                         kind=kind)
        cols.append(j)
        pairs.append((model.inputs[j], a))
    units = {model.input_units[j] for j in cols}
    unit = units.pop() if len(units) == 1 else "-"
    if len(cols) == 1:
        return model.B[:, cols[0]], pairs[0][1], tuple(pairs), pairs[0][0], unit
    m = np.zeros(model.n_inputs)
    for j, (_, a) in zip(cols, pairs):
        m[j] = a
    return model.B @ m, 1.0, tuple(pairs), "+".join(n for n, _ in pairs), unit


def _initial_state(model: StateSpace, x0: Any) -> np.ndarray | None:
    """x0 as a vector: a mapping {state: value} (names, 'beta'/'v', units) or an array."""
    if x0 is None:
        return None
    if isinstance(x0, Mapping):
        vec = np.zeros(model.n_states)
        seen: set[int] = set()
        for name, value in x0.items():
            i, factor = model.state_factor(str(name))
            if i in seen:
                raise InputError(f"the initial {model.states[i]} is given twice", field="x0")
            seen.add(i)
            unit = "rad" if factor != 1.0 and name == "beta" else (
                "m/s" if factor != 1.0 else model.state_units[i])
            vec[i] = factor * signal_value(value, unit, field=f"initial {name}")
        return vec
    vec = np.asarray(x0, dtype=float).reshape(-1)
    if vec.size != model.n_states:
        raise ModelError(f"x0 must have {model.n_states} entries ({', '.join(model.states)}), "
                         f"got {vec.size}")
    if not np.all(np.isfinite(vec)):
        raise InputError("x0 must be finite", field="x0")
    return vec


def _time_grid(t_end: Any, n_points: int, t: Any) -> tuple[np.ndarray, float | None]:
    """The checked time grid and its step when it is uniform (None otherwise): the
    caller's ``t``, or ``n_points`` from 0 to ``t_end`` (linspace, step t_end/(N - 1))."""
    if t_end is not None:
        try:
            t_end_f = float(t_end)
        except (TypeError, ValueError):
            raise InputError(f"t_end must be a time in seconds, got {t_end!r}",
                             field="t_end") from None
        if not (math.isfinite(t_end_f) and t_end_f > 0):
            raise InputError(f"t_end must be a finite positive time [s], got {t_end!r}",
                             field="t_end")
    if t is not None:
        grid = np.asarray(t, dtype=float).reshape(-1)
        h = _uniform_step(grid) if grid.size >= 3 else None
        uniform = h is not None and h > 0 and grid[0] >= 0   # finite and increasing too
        if not uniform and (grid.size < 2 or not np.all(np.isfinite(grid)) or grid[0] < 0
                            or not np.all(np.diff(grid) > 0)):
            raise InputError("t must be a strictly increasing grid of at least two finite "
                             "times >= 0 [s]", field="t")
        if t_end is not None and abs(grid[-1] - t_end_f) > 1e-9 * t_end_f:
            raise InputError(f"t ends at {grid[-1]:g} s but t_end = {t_end_f:g} s; give one "
                             "or make them agree", field="t_end")
        return grid, (float(h) if uniform else None)
    if t_end is None:
        raise InputError("t_end [s] (or an explicit grid t) is required", field="t_end")
    if isinstance(n_points, bool) or int(n_points) != n_points or n_points < 2:
        raise InputError(f"n_points must be an integer >= 2, got {n_points!r}",
                         field="n_points")
    grid = np.linspace(0.0, t_end_f, int(n_points))
    return grid, float(grid[-1] - grid[0]) / (grid.size - 1)


#: One modal basis per model (a StateSpace is frozen: its A never changes).
_BASES: "weakref.WeakKeyDictionary[StateSpace, ModalBasis]" = weakref.WeakKeyDictionary()


def _basis(model: StateSpace) -> ModalBasis:
    """The real eigenbasis of ``model.A`` (AERO0003 summary eqs. 3.16-3.17), computed once
    per model."""
    basis = _BASES.get(model)
    if basis is None:
        basis = _BASES[model] = ModalBasis.from_matrix(model.A)
    return basis


def request_memory(n_states: int, n_points: int, histories: int = 2, *,
                   document: bool = False) -> float:
    """Memory estimate [bytes] of a response of ``n_points`` times ``n_states`` states and
    ``histories`` time histories (analytic, numerical, their difference), with its text when
    ``document`` (JSON or CSV); see :mod:`flightdyn.limits`."""
    per_value = limits.BYTES_PER_VALUE + (limits.BYTES_PER_TEXT_VALUE if document else 0)
    return float(n_points) * (n_states * max(1, histories) + 2) * per_value


def check_request_size(n_states: int, n_points: int, method: "ResponseMethod | str", *,
                       t_end: float | None = None, step: float | None = None,
                       numerical_method: "NumericalMethod | str" = NumericalMethod.RK45,
                       document: bool = False) -> None:
    """Refuse (:class:`flightdyn.limits.LimitError`) a response request above the memory
    limit (points x states x histories) or, for a fixed-step method, above the step limit
    (t_end / step), before anything is allocated."""
    method = parse_option(ResponseMethod, method, "method")
    nm = parse_option(NumericalMethod, numerical_method, "numerical method")
    hist = {ResponseMethod.ANALYTIC: 1, ResponseMethod.NUMERICAL: 1,
            ResponseMethod.BOTH: 3}[method]
    limits.check_memory(request_memory(n_states, n_points, hist, document=document),
                        f"a response of {n_points} points x {n_states} states x {hist} "
                        f"time histor{'y' if hist == 1 else 'ies'}", field="n_points",
                        hint="use fewer points")
    try:
        te = float(t_end)  # type: ignore[arg-type]
        h = float(step) if step is not None else te / max(1, n_points - 1)
    except (TypeError, ValueError):
        return  # response() names the bad value
    if nm.fixed_step and method is not ResponseMethod.ANALYTIC and h > 0 \
            and math.isfinite(h) and math.isfinite(te):
        limits.check_steps(max(te / h, n_points - 1),
                           f"{nm.value} over {te:g} s with a step of {h:g} s",
                           field="step", hint="use a longer step")


def response(model: StateSpace, inputs: str | Mapping[str, Any] | None = None,
             kind: InputKind | str = InputKind.STEP, amplitude: Any = None,
             t_end: float | None = None, *, n_points: int = 1001, t: Any = None,
             ramp_time: float | None = None, x0: Any = None,
             method: ResponseMethod | str = ResponseMethod.ANALYTIC,
             numerical_method: NumericalMethod | str = NumericalMethod.RK45,
             rtol: float = DEFAULT_RTOL, atol: Any = None,
             step: float | None = None, progress: Progress | None = None,
             **deprecated: Any) -> ResponseResult:
    """Time response of ``model`` to an elementary input, analytic and/or numerical.

    The analytical solution is the modal series (AERO0003 summary
    eqs. 3.22-3.36; Cook, *Flight Dynamics Principles*, 2nd ed., ch. 5,
    eqs. 5.97-5.98) with the exact matrix-exponential fallback (summary
    eq. 3.11; Van Loan, IEEE TAC 23(3), 1978); the numerical one is
    :func:`numerical_solution`.  Comparing both is the course's chapter 4
    assignment.

    Parameters
    ----------
    model : StateSpace
        Linear model x' = A x + B u [SI, rad].
    inputs : str or mapping of str to amplitude
        (``input=`` is still accepted in this release, with a DeprecationWarning: it
        shadowed the builtin.) An input name, e.g. 'eta' (or an alias: 'elevator', 'de', 'aileron', ...;
        ModelError listing the valid names otherwise), or several at once,
        ``{'xi': '1 deg', 'zeta': '0.66 deg'}``: the same input shape on each with its
        own amplitude, solved as one superposition (u = g(t) m, d = V^-1 B m).
        May be None for ``kind='free'``.
    kind : InputKind or str
        'step', 'ramp', 'ramp-hold', 'impulse' or 'free'.
    amplitude : float or str, optional
        For a single named input (default 1 in its SI unit), in the input's SI unit
        (rad for control surfaces) or as a string with units ('2 deg'): the step size;
        the ramp *slope* per second [unit/s]; the ramp-hold *held value*, reached at
        ``ramp_time``; the impulse area [unit s].  Not with a mapping or 'free'.
    t_end : float
        Final time [s], > 0; the grid is ``linspace(0, t_end, n_points)``.
    n_points : int
        Number of grid points (>= 2) when ``t`` is not given.
    t : array_like, optional
        Explicit strictly increasing grid [s] starting at or after 0.
    ramp_time : float
        t0 [s] of 'ramp-hold' (required there, > 0; may exceed t_end);
        not accepted for other kinds.
    x0 : dict or array_like, optional
        Initial state: {state: value} (values SI or strings with units, e.g.
        ``{'v': '1 m/s', 'p': '2 deg/s'}``; 'beta' is accepted for the sideslip of a
        model in v form and 'v' for one in beta form) or an array in state order [SI].
        Required for 'free'; otherwise added to the forced response.
    method : ResponseMethod or str
        'analytic', 'numerical' or 'both'.
    numerical_method : NumericalMethod or str
        'rk45' (default), 'rk23', 'dop853', 'radau', 'bdf', 'lsoda', 'zoh', or the
        fixed-step 'euler', 'newmark', 'rk4'.
    rtol, atol : float
        Tolerances of the ``solve_ivp`` integrators (see :func:`numerical_solution`).
    step : float, optional
        Step [s] of a fixed-step numerical method (at most this, landing on the grid).
    progress : callable, optional
        ``progress(done, total)``: the time reached [s] of the numerical solution, now and
        then during a solve_ivp run (:mod:`flightdyn.progress`); never printed.

    Returns
    -------
    ResponseResult
        With ``request`` (to recompute it on another grid, :func:`zoom_response`) and
        ``warnings`` (small-perturbation range).
    """
    if not isinstance(model, StateSpace):
        raise ModelError(f"model must be a StateSpace, got {type(model).__name__}")
    input = _old_input_keyword(inputs, deprecated)
    kind = parse_option(InputKind, kind, "kind")
    method = parse_option(ResponseMethod, method, "method")
    numerical_method = parse_option(NumericalMethod, numerical_method, "numerical method")
    if kind is InputKind.FREE:  # u = 0: an input named anyway only labels the result
        label = None if input is None else (
            model.input_name(input) if isinstance(input, str) else None)
        b, amp, pairs, input_unit = np.zeros(model.n_states), 0.0, (), "-"
    else:
        b, amp, pairs, label, input_unit = _input_vector(model, input, amplitude, kind)
    if kind is InputKind.RAMP_HOLD:
        ramp_time = _check_ramp_time(ramp_time)
    elif ramp_time is not None:
        raise InputError(f"ramp_time applies only to kind 'ramp-hold', not '{kind.value}'",
                         field="ramp_time")
    if t is None and not isinstance(n_points, bool) and isinstance(n_points, (int, np.integer)):
        check_request_size(model.n_states, int(n_points), method, t_end=t_end, step=step,
                           numerical_method=numerical_method)
    grid, h = _time_grid(t_end, n_points, t)
    x_init = _initial_state(model, x0)
    if kind is InputKind.FREE and x_init is None:
        raise InputError("kind 'free' needs the initial state x0 (dict name -> value "
                         "or array)", field="x0")
    request = ResponseRequest(model, kind, pairs, ramp_time,
                              None if x_init is None else tuple(float(v) for v in x_init),
                              method.value, numerical_method.value, float(rtol), atol, step)
    return _solve(request, grid, h, b, amp, label, input_unit, x_init,
                  check_progress(progress))


def _old_input_keyword(inputs: Any, deprecated: dict) -> Any:
    """``inputs``, or the value of the old keyword ``input`` (one release, with a warning)."""
    if "input" in deprecated:
        import warnings
        if inputs is not None:
            raise InputError("give the inputs once: 'inputs' (the new name) or 'input' "
                             "(the old one), not both", field="inputs")
        warnings.warn("response(input=...) is deprecated and will be removed in 0.3: use "
                      "response(inputs=...)", DeprecationWarning, stacklevel=3)
        inputs = deprecated.pop("input")
    if deprecated:
        raise TypeError(f"response() got unexpected keyword argument(s): "
                        f"{', '.join(sorted(deprecated))}")
    return inputs


def _solve(request: ResponseRequest, grid: np.ndarray, h: float | None, b: np.ndarray,
           amp: float, label: str | None, input_unit: str,
           x_init: np.ndarray | None, progress: Progress | None = None) -> ResponseResult:
    """The response on ``grid`` (``h`` its step when it is uniform: linspace(0, t_end, N)
    built here, or a caller's grid found uniform by :func:`_time_grid`; else None)."""
    model, kind = request.model, request.kind
    method = ResponseMethod(request.method)

    def wrap(sol: Solution) -> TimeHistory:
        return TimeHistory(sol.t, sol.x, model.states, model.state_units, sol.method,
                           kind, label, amp, request.ramp_time, sol.notes, input_unit,
                           request.inputs)

    analytic = numerical = comparison = None
    if method in (ResponseMethod.ANALYTIC, ResponseMethod.BOTH):
        # the fast path: the grid is checked (or built) and A is a StateSpace's, finite and
        # square, so neither is checked again, and the model's basis is decomposed once
        x0 = np.zeros(model.n_states) if x_init is None else x_init
        analytic = wrap(analytic_checked(model.A, np.asarray(b, dtype=float), grid, kind,
                                         float(amp), request.ramp_time, x0, _basis(model),
                                         h))
    if method in (ResponseMethod.NUMERICAL, ResponseMethod.BOTH):
        numerical = wrap(numerical_solution(model.A, b, grid, kind, amp,
                                            ramp_time=request.ramp_time, x0=x_init,
                                            method=request.numerical_method,
                                            rtol=request.rtol, atol=request.atol,
                                            step=request.step, progress=progress))
    if analytic is not None and numerical is not None:
        comparison = compare(analytic, numerical)
    return ResponseResult(model.name, analytic, numerical, comparison, model.airspeed, request)


def _request_vector(request: ResponseRequest) -> tuple[np.ndarray, float, str | None, str]:
    if not request.inputs:
        return np.zeros(request.model.n_states), 0.0, None, "-"
    b, amp, _, label, unit = _input_vector(request.model, dict(request.inputs), None,
                                           request.kind)
    return b, amp, label, unit


# ----------------------------------------------------------------------------
# The fast modes' window (the zoomed figure of the chapter-4 plots)
# ----------------------------------------------------------------------------

#: Named modes drawn in the zoomed figure over the fast motion.
FAST_MODES = (ModeName.SHORT_PERIOD, ModeName.DUTCH_ROLL, ModeName.ROLL)


def fast_window(model: StateSpace, *, ramp_time: float | None = None) -> float | None:
    """Length [s] of a window that shows the fast modes, or None if none stands out.

    The fast modes are the short period, Dutch roll and roll subsidence when
    :func:`flightdyn.linear.modes.eigen_analysis` names them, otherwise the roots
    above the largest gap (a factor of at least 10) in |lambda|. Each needs about
    4.6/|Re lambda| (decay to 1 %) and, when oscillatory, at least two periods and at
    most eight; the window is the longest of them, extended past a ramp-hold's kink
    t0 by the same length so the corner and the response to it show.
    """
    roots = _fast_roots(model)
    if not roots:
        return None
    lengths = []
    for lam in roots:
        decay = 4.6 / abs(lam.real) if lam.real != 0 else math.inf
        if lam.imag != 0:
            period = 2.0 * math.pi / abs(lam.imag)
            lengths.append(min(max(decay, 2.0 * period), 8.0 * period))
        elif math.isfinite(decay):
            lengths.append(decay)
    if not lengths:
        return None
    window = max(lengths)
    if ramp_time is not None:
        window += ramp_time
    return float(window)


def _fast_roots(model: StateSpace) -> list[complex]:
    try:
        analysis = eigen_analysis(model)
    except (FlightdynError, ValueError, np.linalg.LinAlgError):
        analysis = None
    if analysis is not None:
        named = [m.eigenvalue for m in analysis.modes if m.name in FAST_MODES]
        if named:
            return named
    lam = np.linalg.eigvals(model.A)
    mags = np.sort(np.abs(lam[np.abs(lam) > 1e-9]))
    if mags.size < 2:
        return []
    ratios = mags[1:] / mags[:-1]
    k = int(np.argmax(ratios))
    if ratios[k] < 10.0:
        return []
    cut = mags[k + 1]
    return [complex(z) for z in lam if abs(z) >= cut and z.imag >= 0]


def zoom_response(result: ResponseResult, t_end: float | None = None, *,
                  n_points: int = 1001) -> ResponseResult:
    """The same response on [0, t_end] with ``n_points`` points (default: the fast modes'
    window of :func:`fast_window`); InputError when the result holds no request or no
    fast mode stands out."""
    request = result.request
    if request is None:
        raise InputError("this result does not record what was asked; compute it with "
                         "response()", field="result")
    if t_end is None:
        t_end = fast_window(request.model, ramp_time=request.ramp_time)
        if t_end is None:
            raise InputError("no fast mode stands out in this model; give t_end",
                             field="t_end")
    grid, h = _time_grid(t_end, n_points, None)
    b, amp, label, unit = _request_vector(request)
    x_init = None if request.x0 is None else np.array(request.x0)
    return _solve(request, grid, h, b, amp, label, unit, x_init)
