"""A wheel built from the checkout carries what an installed annotator needs: the scissor mesh
(package data), one version, and a working `annotator serve` on the bundled sample, run from a
folder outside the repository with only the installed wheel on the path.

Built with ``pip wheel --no-deps`` (no build isolation when this venv's setuptools is new
enough, so no download), installed with ``pip install --no-deps --target`` into a temporary
folder; the dependencies (viser, numpy, ...) come from this venv.
"""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

from annotator._viser_client import ViserTestClient
from annotator.app.scene import scissor_parts

REPO = Path(__file__).resolve().parent.parent
SAMPLE = REPO / "datasets" / "sample" / "sample.h5"

# Both tests together: 4-18 s on the shared 2-core machine (no build isolation), so marked slow.
pytestmark = pytest.mark.slow


def _source_files() -> list[str]:
    """What a clean clone would hold of the package, plus this checkout's uncommitted files."""
    try:
        out = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "--", "annotator", "pyproject.toml",
                              "README.md"], cwd=REPO, capture_output=True, text=True, check=True).stdout
        files = [f for f in out.splitlines() if (REPO / f).is_file()]
    except (OSError, subprocess.CalledProcessError):
        files = []
    if not files:  # not a git checkout: every file of the package
        files = [str(p.relative_to(REPO)) for p in [REPO / "pyproject.toml", REPO / "README.md",
                 *(REPO / "annotator").rglob("*")] if p.is_file() and "__pycache__" not in p.parts]
    return files


def _setuptools_is_recent() -> bool:
    try:
        import setuptools
    except ImportError:
        return False
    return int(setuptools.__version__.split(".")[0]) >= 77


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Path:
    """The folder the wheel was installed into (``--target``)."""
    root = tmp_path_factory.mktemp("wheel")
    src = root / "src"
    for rel in _source_files():
        dst = src / rel
        dst.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(REPO / rel, dst)
    dist = root / "dist"
    cmd = [sys.executable, "-m", "pip", "wheel", "--no-deps", "--quiet", "-w", str(dist), str(src)]
    if _setuptools_is_recent():
        cmd.insert(5, "--no-build-isolation")
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    (wheel,) = dist.glob("annotator-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    assert "annotator/assets/scissors.glb" in names, "the scissor mesh is not package data"
    assert "annotator/app/web/static/page.js" in names, "the page script is not package data"
    assert not any(n.startswith(("tests/", "benchmarks/", "datasets/")) for n in names)
    site = root / "site"
    r = subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "--quiet", "--target", str(site), str(wheel)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    return site


def _env(site: Path) -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(site)  # before this venv's editable install of the checkout
    return env


def test_installed_wheel_finds_the_scissor_mesh_and_one_version(installed: Path, tmp_path: Path) -> None:
    code = ("import importlib.metadata as md, annotator, annotator.app.scene as s; "
            "print(annotator.__file__); print(s.SCISSOR_GLB); print(len(s.scissor_glb_bytes())); "
            "print(annotator.__version__, md.version('annotator'))")
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=_env(installed), capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    module, glb, size, versions = r.stdout.splitlines()
    assert Path(module).resolve().is_relative_to(installed.resolve())  # the wheel's, not the checkout's
    assert Path(glb).resolve().is_relative_to(installed.resolve()) and Path(glb).is_file()
    assert int(size) == (REPO / "annotator" / "assets" / "scissors.glb").stat().st_size
    ours, metadata = versions.split()
    assert ours == metadata  # written once: pyproject reads annotator/_version.py


def test_installed_wheel_serves_the_sample_with_the_scissor_mesh(installed: Path, tmp_path: Path) -> None:
    store = tmp_path / "sample.h5"
    shutil.copy2(SAMPLE, store)
    for extra in (SAMPLE.with_name("sample.h5.journal"),):
        if extra.exists():
            shutil.copy2(extra, tmp_path / extra.name)
    shutil.copytree(SAMPLE.with_name("sample.frames"), tmp_path / "sample.frames")
    port = _free_port()
    script = installed / "bin" / "annotator"  # the console script the wheel declares
    assert script.is_file()
    proc = subprocess.Popen([str(script), "serve", str(store), "--annotator", "wheel",
                             "--port", str(port)], cwd=tmp_path, env=_env(installed),
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        # Connect once serve says it is serving: a connection made while the server starts (before
        # its Origin/token guard is in place) is dropped, as a browser's is, and a browser reconnects.
        lines = []
        for line in proc.stdout:
            lines.append(line)
            if "stops the server" in line:
                break
        else:
            raise AssertionError(f"annotator serve exited {proc.wait()}: {''.join(lines)}")
        # The tool's see-through scissor mesh: one mesh node per part of the package's GLB.
        parts = {f"/tool/scissors/{name}": verts for name, verts, _faces, _rgb in scissor_parts()}
        with ViserTestClient(port) as c:
            c.wait_for(lambda: all(c.node(n) is not None for n in parts), timeout=30, what="the scissor mesh's parts")
            sent = {n: np.asarray(c.node(n)["props"]["vertices"], dtype=np.float32).reshape(-1, 3) for n in parts}
        for n, verts in parts.items():
            np.testing.assert_allclose(sent[n], verts, atol=1e-6, err_msg=n)  # float32 m, as the GLB holds them
    finally:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
