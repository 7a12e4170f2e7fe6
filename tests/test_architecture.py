"""The shape of the code (docs/architecture.md): every module sits in a room, imports point down
only, the store and clouds never import upward, the apps never import each other, the CLI uses
public APIs only, private modules stay in their package, the lower rooms import without viser,
the labeling rules without any UI or ML library, no package's modules import each other in a
cycle, modules keep to their size limits, and the provenance, status and host-name literals are
written only in their homes.

Imports are read with ``ast`` from every ``annotator/**/*.py``, function-local ones included (a
lazy import is still a dependency); the cycle rule reads module-level imports only (what runs at
import time). Each rule is one test that lists every violation; known ones that another change
is removing right now are listed with who removes them and left out.
"""

from __future__ import annotations

import ast
import json
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
PKG = REPO / "annotator"

#: Room of each top-level name under annotator/ (docs/architecture.md, "The rooms").
ROOM_OF = {
    "errors": "base", "atomic": "base", "_version": "base", "geometry": "base",
    "clouds": "clouds", "store": "store", "synth": "synth",
    "compare": "compare", "figures": "compare", "report": "compare",
    "model": "model", "labeling": "labeling", "app": "app", "cli": "cli",
    "_viser_client": "support", "assets": "support",
}
#: Which rooms each room may import (itself included). The package root may import anything.
MAY_IMPORT = {
    "base": {"base"},
    "clouds": {"base", "clouds"},
    "store": {"base", "clouds", "store"},
    "synth": {"base", "clouds", "store", "synth"},
    "compare": {"base", "clouds", "store", "compare"},
    "model": {"base", "clouds", "store", "compare", "model"},
    "labeling": {"base", "clouds", "store", "model", "labeling"},
    "app": {"base", "clouds", "store", "compare", "model", "labeling", "app"},
    "cli": {"base", "clouds", "store", "synth", "compare", "model", "labeling", "app", "cli", "root"},
    "support": {"support"},
}
#: The front ends inside app/: none imports another; the app's shared modules import none.
APPS = ("annotator.app.labeling", "annotator.app.review", "annotator.app.vr")

#: Import-rule violations being removed by another change (module -> who and how).
KNOWN_IMPORT_VIOLATIONS: dict[str, str] = {}
#: Modules over their size limit that another change is splitting (module path -> who).
KNOWN_TOO_LONG: dict[str, str] = {
}
#: Module-level import cycles another change is removing (the sorted modules of the cycle -> who).
KNOWN_CYCLES: dict[tuple[str, ...], str] = {
}
#: Libraries the labeling rules never load (a UI, a browser protocol, ML, plotting).
NOT_IN_LABELING = ("viser", "torch", "matplotlib", "websockets")
LIMIT_LINES = 500
CLI_LIMIT_LINES = 300
STORE_LIMIT_LINES = 600  # store/layout.py, the on-disk layout, is one concept of ~550 lines


def module_name(path: Path) -> str:
    parts = list(path.relative_to(REPO).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def all_modules() -> dict[str, Path]:
    return {module_name(p): p for p in sorted(PKG.rglob("*.py")) if "__pycache__" not in p.parts
            and not any(part.startswith(".") or part == "node_modules" for part in p.relative_to(REPO).parts)}


MODULES = all_modules()


def room(mod: str) -> str:
    parts = mod.split(".")
    if mod in ("annotator", "annotator.__main__"):
        return "root"
    return ROOM_OF.get(parts[1], "unknown")


def app_of(mod: str) -> str | None:
    return next((a for a in APPS if mod == a or mod.startswith(a + ".")), None)


@dataclass(frozen=True)
class Import:
    line: int
    module: str        # the module imported (a known module, or the package a name comes from)
    name: str | None   # the name taken from it (``from module import name``), if not a module


def _module_level(tree: ast.Module) -> list[ast.stmt]:
    """The statements that run when the module is imported: the top level and the bodies of its
    ``if`` / ``try`` / ``with`` blocks, but not functions, classes (their imports run when
    called) or ``if TYPE_CHECKING:`` blocks (never at run time)."""
    out: list[ast.stmt] = []
    todo = list(tree.body)
    while todo:
        node = todo.pop(0)
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            continue
        if isinstance(node, ast.If):
            t = node.test
            if (isinstance(t, ast.Name) and t.id == "TYPE_CHECKING") or (
                    isinstance(t, ast.Attribute) and t.attr == "TYPE_CHECKING"):
                todo += node.orelse
                continue
            todo += node.body + node.orelse
        elif isinstance(node, ast.Try):
            todo += node.body + node.orelse + node.finalbody + [s for h in node.handlers for s in h.body]
        elif isinstance(node, (ast.With, ast.AsyncWith)):
            todo += node.body
        else:
            out.append(node)
    return out


def imports_of(mod: str, path: Path, text: str | None = None, *, module_level: bool = False) -> list[Import]:
    """Every import of annotator code in ``path`` (module ``mod``; ``text``: its source, default
    read from ``path``), relative ones resolved; with ``module_level`` only those that run when
    the module is imported (:func:`_module_level`)."""
    text = path.read_text(encoding="utf-8") if text is None else text
    tree = ast.parse(text, filename=str(path))
    package = mod if path.name == "__init__.py" else mod.rpartition(".")[0]
    out: list[Import] = []
    for node in (_module_level(tree) if module_level else ast.walk(tree)):
        if isinstance(node, ast.Import):
            out += [Import(node.lineno, a.name, None) for a in node.names if a.name.split(".")[0] == "annotator"]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")
                anchor = anchor[: len(anchor) - (node.level - 1)]
                base = ".".join(anchor + ([base] if base else []))
            if base.split(".")[0] != "annotator":
                continue
            for a in node.names:
                sub = f"{base}.{a.name}"
                out.append(Import(node.lineno, sub, None) if sub in MODULES else Import(node.lineno, base, a.name))
    return out


def _private(part: str) -> bool:
    return part.startswith("_") and not (part.startswith("__") and part.endswith("__"))


def violations(mod: str, path: Path, text: str | None = None) -> list[str]:
    """The rule violations of module ``mod`` at ``path`` (source ``text``, default read), one
    line each: file:line, what it imports and which rule that breaks."""
    src_room = room(mod)
    found = []
    for imp in imports_of(mod, path, text):
        where = f"{path.relative_to(REPO)}:{imp.line} imports {imp.module}" + (f".{imp.name}" if imp.name else "")
        dst_room = room(imp.module)
        if dst_room == "unknown":
            found.append(f"{where}: {imp.module} is in no room (add it to docs/architecture.md and ROOM_OF)")
            continue
        if src_room != "root" and dst_room not in MAY_IMPORT[src_room]:
            found.append(f"{where}: room {src_room} may not import room {dst_room}")
        src_app, dst_app = app_of(mod), app_of(imp.module)
        if dst_app is not None and src_app != dst_app and src_room == "app":
            found.append(f"{where}: {'app ' + src_app if src_app else 'a shared app module'} imports the app {dst_app}")
        parts = imp.module.split(".")
        for i, part in enumerate(parts):
            if _private(part):
                home = ".".join(parts[:i])
                if not (mod == home or mod.startswith(home + ".")):
                    found.append(f"{where}: {'.'.join(parts[:i + 1])} is private to {home}")
                elif src_room == "cli" and home != "annotator.cli":
                    found.append(f"{where}: the CLI uses public modules only")
                break
        if imp.name and _private(imp.name):
            home = imp.module if (REPO / imp.module.replace(".", "/") / "__init__.py").exists() \
                else imp.module.rpartition(".")[0]
            if src_room == "cli" or not (mod == home or mod.startswith(home + ".")):
                found.append(f"{where}: {imp.name} is a private name of {imp.module}")
    return found


def test_imports_follow_the_room_rules() -> None:
    """Every module is in a room and imports only what its room may (known violations being
    removed elsewhere left out); all violations listed at once."""
    bad = []
    for mod, path in MODULES.items():
        if room(mod) == "unknown":
            bad.append(f"{mod} is in no room: add it to docs/architecture.md and ROOM_OF")
        elif mod not in KNOWN_IMPORT_VIOLATIONS:
            bad += violations(mod, path)
    assert not bad, "\n".join(bad)


def test_the_checker_catches_forbidden_imports() -> None:
    """The rules bite: a store module importing the model, the package root or a private
    clouds module, an app importing another app, a shared app module importing an app, the CLI
    using a private name, each reported; a clouds module using its own private module is fine."""
    cases = {
        "annotator.store.bad": ("from annotator.model import crop\nfrom annotator import __version__\n"
                                "from annotator.clouds._common import x\n",
                                ["room store may not import room model", "room store may not import room root",
                                 "annotator.clouds._common is private to annotator.clouds"]),
        "annotator.app.review": ("from annotator.app.labeling import browser_url\n",
                                 ["app annotator.app.review imports the app annotator.app.labeling"]),
        "annotator.app.web.shell": ("from .. import labeling\n", ["a shared app module imports the app annotator.app.labeling"]),
        "annotator.cli.bad": ("def f():\n    from annotator.store.layout import _helper\n",
                              ["_helper is a private name of annotator.store.layout"]),
        "annotator.clouds.ok": ("from annotator.errors import CloudReadError\nfrom ._common import y\n", []),
        "annotator.labeling.bad": ("def f():\n    from annotator.app import scene\n", ["room labeling may not import room app"]),
    }
    for mod, (code, expected) in cases.items():
        path = REPO / Path(*mod.split(".")).with_suffix(".py")
        got = violations(mod, path, code)
        assert len(got) == len(expected), (mod, got)
        for e in expected:
            assert any(e in g for g in got), (mod, e, got)


def test_lower_rooms_import_without_viser() -> None:
    """What scripts and the model use loads no viser (nor torch or matplotlib, which their
    rooms import lazily)."""
    mods = ["annotator.store", "annotator.clouds", "annotator.geometry", "annotator.compare",
            "annotator.figures", "annotator.report", "annotator.synth", "annotator.model.export"]
    code = ("import sys\n" + "".join(f"import {m}\n" for m in mods)
            + "print(sorted(m for m in ('viser', 'torch', 'matplotlib') if m in sys.modules))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, cwd=REPO)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "[]"


def test_module_size_limits() -> None:
    """Every module keeps to its limit (the CLI's is lower); all that do not, listed at once."""
    bad = []
    for path in MODULES.values():
        rel = path.relative_to(REPO).as_posix()
        if rel in KNOWN_TOO_LONG:
            continue
        limit = CLI_LIMIT_LINES if rel.startswith("annotator/cli/") else \
            STORE_LIMIT_LINES if rel.startswith("annotator/store/") else LIMIT_LINES
        n = len(path.read_text(encoding="utf-8").splitlines())
        if n > limit:
            bad.append(f"{rel}: {n} lines (limit {limit}): split it by concept")
    assert not bad, "\n".join(bad)


def import_graph(modules: dict[str, Path], texts: dict[str, str] | None = None) -> dict[str, set[str]]:
    """Module -> the annotator modules it imports at module level (``from pkg import name``
    counts as importing ``pkg``); ``texts``: sources by module, default read from the files."""
    graph: dict[str, set[str]] = {}
    for mod, path in modules.items():
        text = None if texts is None else texts[mod]
        found = {f"{i.module}.{i.name}" if f"{i.module}.{i.name}" in modules else i.module
                 for i in imports_of(mod, path, text, module_level=True)}
        graph[mod] = {m for m in found if m in modules and m != mod}
    return graph


def cycles(graph: dict[str, set[str]]) -> list[tuple[str, ...]]:
    """The import cycles of ``graph``: each strongly connected component of more than one
    module (Tarjan's algorithm, iterative), its modules sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    on_stack: set[str] = set()
    stack: list[str] = []
    found: list[tuple[str, ...]] = []
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = len(index)
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(graph.get(child, ())))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                comp = []
                while True:
                    m = stack.pop()
                    on_stack.discard(m)
                    comp.append(m)
                    if m == node:
                        break
                if len(comp) > 1:
                    found.append(tuple(sorted(comp)))
    return sorted(found)


def test_no_import_cycles() -> None:
    """No modules import each other in a cycle when they load (function-local and
    ``if TYPE_CHECKING:`` imports aside), in any package; known cycles being removed elsewhere
    left out."""
    found = [c for c in cycles(import_graph(MODULES)) if c not in KNOWN_CYCLES]
    assert not found, "import cycles:\n" + "\n".join(" <-> ".join(c) for c in found)


def test_the_cycle_check_bites() -> None:
    """A cycle through a package's ``__init__`` or two modules is found; a function-local or a
    ``TYPE_CHECKING`` import back is not one."""
    names = ["annotator.labeling.a", "annotator.labeling.b", "annotator.labeling.c", "annotator.labeling"]
    mods = {m: REPO / Path(*m.split(".")).with_suffix(".py") for m in names}
    mods["annotator.labeling"] = REPO / "annotator" / "labeling" / "__init__.py"
    texts = {
        "annotator.labeling.a": "from annotator.labeling.b import x\n",
        "annotator.labeling.b": "try:\n    from . import a\nexcept ImportError:\n    pass\n",
        "annotator.labeling.c": ("from typing import TYPE_CHECKING\nfrom annotator.labeling import thing\n"
                                 "if TYPE_CHECKING:\n    from annotator.labeling import a\n"
                                 "def f():\n    from annotator.labeling import b\n"),
        "annotator.labeling": "from annotator.labeling.c import thing\n",
    }
    assert cycles(import_graph(mods, texts)) == [("annotator.labeling", "annotator.labeling.c"),
                                                 ("annotator.labeling.a", "annotator.labeling.b")]
    texts["annotator.labeling.b"] = "def f():\n    from . import a\n"
    texts["annotator.labeling.c"] = "if TYPE_CHECKING:\n    from annotator.labeling import thing\n"
    assert cycles(import_graph(mods, texts)) == []


def test_labeling_loads_no_ui_or_ml_library() -> None:
    """Every module of annotator.labeling, and every model module one of them imports (even
    lazily), imported in a fresh interpreter, loads none of viser, torch, matplotlib or
    websockets: the rules run in a script or a test without them."""
    mods = sorted(m for m in MODULES if room(m) == "labeling")
    used = sorted({i.module for m in mods for i in imports_of(m, MODULES[m]) if room(i.module) == "model"})
    assert "annotator.labeling.session" in mods
    code = ("import sys, json\n" + "".join(f"import {m}\n" for m in mods + used)
            + f"print(json.dumps(sorted(m for m in {NOT_IN_LABELING!r} if m in sys.modules)))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, cwd=REPO)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout) == [], f"importing {mods + used} loads {r.stdout.strip()}"


def import_cycles(package: str) -> list[list[str]]:
    """The import cycles among the modules of ``package`` (function-local and TYPE_CHECKING
    imports included), each as the modules of one strongly connected component, sorted."""
    mods = {m: p for m, p in MODULES.items() if m == package or m.startswith(package + ".")}
    graph = {m: {i.module for i in imports_of(m, p) if i.module in mods and i.module != m} for m, p in mods.items()}
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    found: list[list[str]] = []

    def visit(m: str) -> None:  # Tarjan's strongly connected components
        index[m] = low[m] = len(index)
        stack.append(m)
        for n in sorted(graph[m]):
            if n not in index:
                visit(n)
                low[m] = min(low[m], low[n])
            elif n in stack:
                low[m] = min(low[m], index[n])
        if low[m] == index[m]:
            comp = []
            while not comp or comp[-1] != m:
                comp.append(stack.pop())
            if len(comp) > 1:
                found.append(sorted(comp))

    for m in sorted(graph):
        if m not in index:
            visit(m)
    return found


@pytest.mark.parametrize("package", ["annotator.model", "annotator.synth"])
def test_no_import_cycle_inside_the_package(package: str) -> None:
    """Issue 22: e.g. crop (the lowest model module) once reached up into train and trainset."""
    assert import_cycles(package) == []


def test_the_cycle_finder_finds_a_cycle(monkeypatch) -> None:
    real = imports_of

    def with_cycle(mod, path, text=None):
        extra = [Import(1, "annotator.model.train", None)] if mod == "annotator.model.crop" else []
        return real(mod, path, text) + extra

    monkeypatch.setattr(sys.modules[__name__], "imports_of", with_cycle)
    cycles = import_cycles("annotator.model")
    assert any({"annotator.model.crop", "annotator.model.train"} <= set(c) for c in cycles), cycles


def test_only_figures_draws_with_matplotlib() -> None:
    """Issue 22: every figure is in annotator.figures; no other module imports matplotlib."""
    bad = []
    for mod, path in MODULES.items():
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
                [node.module or ""] if isinstance(node, ast.ImportFrom) else []
            if mod != "annotator.figures" and any(n.split(".")[0] == "matplotlib" for n in names):
                bad.append(f"{path.relative_to(REPO)}:{node.lineno}")
    assert not bad, "draw in annotator/figures.py: " + ", ".join(bad)


#: Where each vocabulary lives (docs/architecture.md, "Vocabularies"); the checks below find its
#: literals nowhere else in annotator/.
VOCABULARY_HOMES = {
    "provenance": "annotator/store/provenance.py",
    "status": "annotator/store/status.py",
    "host": "annotator/app/web/hosts.py",
}
#: Literals outside their home with the reason (a module that may import nothing of annotator).
VOCABULARY_EXEMPT = {
    ("annotator/_viser_client.py", "host"): "the test client is support: it imports nothing of annotator",
}
#: A provenance prefix or suffix inside a quoted string (f-strings included), as a grep sees it.
PROVENANCE_LITERAL = re.compile(r"""["'](model|suggest|import|import-planes):|\s(corrected|accepted|adjusted)["']""")
#: A quoted loopback or wildcard host name (not a host inside a sentence, e.g. a help text's URL).
HOST_LITERAL = re.compile(r"""["'](localhost|127\.0\.0\.1|::1|\[::1\]|0\.0\.0\.0|::|\[::\])["']""")
STATUS_WORDS = frozenset({"ok", "unsure", "skip", "deleted", "unlabeled"})


def vocabulary_literals(rel: str, text: str) -> list[str]:
    """The vocabulary literals of one module (``rel``: its path under the repo) outside their
    homes, one ``file:line: ...`` each. Provenance and hosts by a grep of quoted literals (any
    line: a docstring writes them as ``model:ID``, unquoted); a status by ``ast``: a string
    constant that is exactly a status word, outside docstrings, for the words are also prose."""
    found = []
    for kind, pattern in (("provenance", PROVENANCE_LITERAL), ("host", HOST_LITERAL)):
        if rel == VOCABULARY_HOMES[kind] or (rel, kind) in VOCABULARY_EXEMPT:
            continue
        for n, line in enumerate(text.splitlines(), 1):
            m = pattern.search(line)
            if m and not line.lstrip().startswith("#"):
                found.append(f"{rel}:{n}: {kind} literal {m.group()} (use {VOCABULARY_HOMES[kind]})")
    if rel != VOCABULARY_HOMES["status"]:
        tree = ast.parse(text)
        docs = {id(node.body[0].value) for node in ast.walk(tree)
                if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef))
                and node.body and isinstance(node.body[0], ast.Expr) and isinstance(node.body[0].value, ast.Constant)}
        lines = sorted({node.lineno for node in ast.walk(tree) if isinstance(node, ast.Constant)
                        and node.value in STATUS_WORDS and id(node) not in docs})
        found += [f"{rel}:{n}: status literal (use {VOCABULARY_HOMES['status']})" for n in lines]
    return found


def test_vocabularies_have_one_home() -> None:
    """Issue 22: provenance strings, statuses and loopback / wildcard host names are written only
    in their homes (store/provenance.py, store/status.py, app/web/hosts.py); everything else
    builds, parses and compares through them. All places listed at once."""
    bad = []
    for path in MODULES.values():
        bad += vocabulary_literals(path.relative_to(REPO).as_posix(), path.read_text(encoding="utf-8"))
    assert not bad, "\n".join(bad)


def test_the_vocabulary_check_bites() -> None:
    """Each kind of literal is found where it steers behaviour; prose, docstrings and the homes
    pass."""
    code = ('"""A docstring may say ok, or ``model:ID``."""\n'
            'def f(d, m, host="127.0.0.1"):\n'
            '    """Skip it if "deleted"."""\n'
            '    if d.status in ("ok", "unsure"):\n'
            '        return f"model:{m} corrected"\n'
            '    print("the status is ok; see http://localhost:8080")\n'
            '    return d.provenance == f"suggest:{m} accepted"\n')
    got = vocabulary_literals("annotator/x.py", code)
    want = ['annotator/x.py:5: provenance literal "model:', 'annotator/x.py:7: provenance literal "suggest:',
            'annotator/x.py:2: host literal "127.0.0.1"', "annotator/x.py:4: status literal"]
    assert len(got) == len(want) and all(g.startswith(w) for g, w in zip(got, want)), got
    assert vocabulary_literals(VOCABULARY_HOMES["status"], 'OK = "ok"\n') == []
