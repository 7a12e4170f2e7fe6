"""The ``annotator`` command line: a thin layer over the Python API.

Each topic module in this package exposes ``COMMANDS``, a dict of subcommand name -> function;
tyro turns each function's signature and docstring into that subcommand's ``--help``. Topic
modules import heavy dependencies (torch, viser) inside the functions, so ``--help`` stays fast.
"""

from __future__ import annotations

import os
import sys
from typing import Callable

from annotator.errors import AnnotatorError

__all__ = ["main", "all_commands"]


def all_commands() -> dict[str, Callable]:
    from annotator.cli import app_cmds, data_cmds, detect_cmds, model_cmds, report_cmds, store_cmds

    commands: dict[str, Callable] = {"version": version}
    for module in (store_cmds, data_cmds, app_cmds, model_cmds, detect_cmds, report_cmds):
        for name, fn in module.COMMANDS.items():
            if name in commands:
                raise RuntimeError(f"subcommand {name!r} is defined twice")
            commands[name] = fn
    return dict(sorted(commands.items()))


def version() -> None:
    """Print the annotator version."""
    from annotator import __version__

    print(f"annotator {__version__}")


def _show_warning(message, category, filename, lineno, file=None, line=None) -> None:  # noqa: ANN001
    print(f"annotator: warning: {message}", file=sys.stderr if file is None else file)


def main(argv: list[str] | None = None) -> int:
    import warnings

    import tyro

    warnings.showwarning = _show_warning  # one readable line, not a source location, on the CLI
    args = sys.argv[1:] if argv is None else argv
    try:
        result = tyro.extras.subcommand_cli_from_dict(
            all_commands(),
            prog="annotator",
            description="Demonstrate, learn and review 5-DoF cutting planes on point clouds.",
            args=args,
        )
        sys.stdout.flush()
    except BrokenPipeError:
        # the reader went away (``annotator info S.h5 | head``): stop quietly, as other tools do;
        # stdout goes to devnull so the interpreter's last flush raises nothing either
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    except AnnotatorError as exc:
        print(f"annotator: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("annotator: interrupted", file=sys.stderr)
        return 130
    return int(result) if isinstance(result, int) else 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
