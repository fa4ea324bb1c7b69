"""Shared fixtures: the repository root and the `catcheck` command-line program the package is
compared with (``CATCHECK_BIN``, else target/release/catcheck, built if missing)."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _binary():
    env = os.environ.get("CATCHECK_BIN")
    if env:
        return pathlib.Path(env)
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    if not target.is_absolute():
        target = ROOT / target
    b = target / "release" / "catcheck"
    if not b.exists():
        subprocess.run(["cargo", "build", "--release", "--bin", "catcheck"], cwd=ROOT, check=True)
    return b


class Cli:
    """Runs the command-line program from the repository root."""

    def __init__(self, path):
        self.path = path

    def run(self, *args, ok=(0, 1)):
        p = subprocess.run([str(self.path), *map(str, args)], cwd=ROOT, capture_output=True,
                           text=True)
        assert p.returncode in ok, (args, p.returncode, p.stderr)
        return p

    def json(self, *args, ok=(0, 1)):
        return json.loads(self.run(*args, "--json", ok=ok).stdout)

    def error(self, *args):
        """The message of a refused command (status 2), without its `catcheck: ` prefix."""
        p = self.run(*args, ok=(2,))
        msg = p.stderr.strip()
        assert msg.startswith("catcheck: "), msg
        return msg[len("catcheck: "):]


@pytest.fixture(scope="session")
def cli():
    return Cli(_binary())


@pytest.fixture(scope="session")
def root():
    return ROOT
