"""The ``comres`` command. Each sub-command lives in its own module with ``register(sub)``."""

from __future__ import annotations

import argparse
import importlib
import re
import sqlite3
import sys
from collections.abc import Sequence

from comres import __version__
from comres.cli.checks import one_line

#: Sub-command modules; each defines ``register(subparsers)`` which adds a parser whose
#: ``func`` default takes the parsed namespace and returns an exit code.
COMMAND_MODULES = (
    "comres.cli.run_cmd",
    "comres.cli.render_cmd",
    "comres.cli.backend_cmd",
    "comres.cli.bench_cmd",
    "comres.cli.report_cmd",
)


class CliError(Exception):
    """A user error: printed as one line, exit code 2."""


#: Operating-system errors that bad paths on the command line cause (bad input, exit 2).
USER_OS_ERRORS = (
    FileExistsError,
    FileNotFoundError,
    IsADirectoryError,
    NotADirectoryError,
    PermissionError,
)


def _describe(exc: BaseException) -> str:
    """One line for a user error: an OS error's reason and path(s), else its message."""
    if isinstance(exc, OSError) and exc.strerror and exc.filename is not None:
        paths = " -> ".join(str(f) for f in (exc.filename, exc.filename2) if f is not None)
        return one_line(f"{exc.strerror}: {paths}")
    if isinstance(exc, sqlite3.DatabaseError):
        return one_line(f"database error: {exc}")
    return one_line(exc)


#: Options whose value is a cell ``ROW,COL``: argparse takes ``-1,5`` for an option and says
#: only "expected one argument", so such a value is glued on (``--target=-1,5``) and its own
#: check names the problem.
_CELL_OPTIONS = ("--start", "--target")
_NEGATIVE_VALUE = re.compile(r"^-\d")


def _glue_negative_cells(argv: Sequence[str]) -> list[str]:
    out: list[str] = []
    it = iter(argv)
    for tok in it:
        if tok == "--":
            return [*out, tok, *it]
        if tok in _CELL_OPTIONS:
            nxt = next(it, None)
            if nxt is not None and _NEGATIVE_VALUE.match(nxt):
                out.append(f"{tok}={nxt}")
                continue
            out.append(tok)
            if nxt is not None:
                out.append(nxt)
            continue
        out.append(tok)
    return out


def build_parser() -> argparse.ArgumentParser:
    """The full argument parser."""
    parser = argparse.ArgumentParser(
        prog="comres",
        description="Coordinated multi-robot exploration and search (COMRES-VLM and baselines).",
    )
    parser.add_argument("--version", action="version", version=f"comres {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for mod_name in COMMAND_MODULES:
        try:
            mod = importlib.import_module(mod_name)
        except ModuleNotFoundError as exc:
            if exc.name == mod_name:
                continue
            raise
        mod.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point; returns the process exit code."""
    parser = build_parser()
    args = parser.parse_args(_glue_negative_cells(sys.argv[1:] if argv is None else argv))
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        code: int = args.func(args)
        return code
    except BrokenPipeError:  # output piped into `head` and the like
        return 0
    except (CliError, ValueError, sqlite3.DatabaseError, *USER_OS_ERRORS) as exc:
        print(f"comres {args.command}: error: {_describe(exc)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"comres {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
