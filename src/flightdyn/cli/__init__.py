"""The ``flightdyn`` command line.

The CLI only parses arguments, calls the public API and formats the results.
``--json`` prints one JSON document on stdout and nothing else. A user's
mistake prints one paragraph on stderr (``error: ...``) and exits non-zero:
2 for usage errors (options, argument values), 1 for a bad input file; never
a traceback.

A package, one module a group of commands: :mod:`.linear` (the aircraft catalogue, modes,
model export) with :mod:`.response`, :mod:`.nonlinear` (trim, linearize, simulate),
:mod:`.geometry` (geometry, stability, derivatives), :mod:`.handling` (handling, tf, sas),
:mod:`.rotor` (with :mod:`.rotor_common`) and :mod:`.demo`; :mod:`.common` holds what they
share (loading targets, output, errors). Each command module lists its commands in
``COMMANDS`` and imports only :mod:`.common` (and the library), never this root, so no
import cycle runs through the root.
"""

from __future__ import annotations

import sys

import click

from .. import __version__
from ..errors import InputError
from .common import SafeGroup, UsageProblem
from .output import add_output_options

# --- root --------------------------------------------------------------------------------------


@click.group(cls=SafeGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="flightdyn")
@click.option("--max-memory", default=None, metavar="SIZE",
              help="Largest memory estimate of one request, e.g. 8GB (default 1 GiB, or "
                   "FLIGHTDYN_MAX_MEMORY); larger requests are refused before they start.")
@click.option("--max-steps", default=None, metavar="N",
              help="Largest number of steps of one fixed-step integration (default 1000000, "
                   "or FLIGHTDYN_MAX_STEPS).")
@click.pass_context
def cli(ctx: click.Context, max_memory: str | None, max_steps: str | None) -> None:
    """flightdyn: aircraft flight dynamics -- linear models, modes and responses.

    TARGET arguments are a catalogue name (see 'flightdyn aircraft list'), a
    .toml aircraft file or a .m matrix file defining A and B. Limits and output-file
    rules: docs/limits.md.
    """
    from .. import limits
    try:
        memory = limits.parse_size(max_memory, field="--max-memory") if max_memory else None
        steps = limits._parse_count(max_steps, "--max-steps") if max_steps else None
        ctx.with_resource(limits.overrides(memory=memory, steps=steps))
        limits.max_memory(), limits.max_steps()  # a bad environment variable: said now
    except InputError as exc:
        raise UsageProblem(f"{exc.field}: {exc.message}") from None


# --- commands defined in their own modules -----------------------------------------------------

def _register_extensions() -> None:
    from .compare import COMMANDS as _compare_commands
    from .demo import COMMANDS as _demo_commands
    from .geometry import COMMANDS as _geometry_commands
    from .handling import COMMANDS as _handling_commands
    from .linear import COMMANDS as _linear_commands
    from .nonlinear import COMMANDS as _nonlinear_commands
    from .report import COMMANDS as _report_commands
    from .rotor import rotor as _rotor
    from .sweep import COMMANDS as _sweep_commands
    cli.add_command(_rotor)
    for cmd in (_linear_commands + _nonlinear_commands + _geometry_commands
                + _handling_commands + _demo_commands + _report_commands
                + _sweep_commands + _compare_commands):
        cli.add_command(cmd)
    add_output_options(cli)  # --plain and --quiet on the root and on every command


_register_extensions()


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``flightdyn`` console script."""
    try:
        cli.main(args=argv, prog_name="flightdyn", standalone_mode=True)
    except SystemExit as exc:
        return int(exc.code or 0)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
