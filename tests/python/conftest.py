import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]

# The package fcv of this build (its Python files beside the compiled module, build/python; docs/python.md §Module):
# $FCV_PYTHONPATH (ctest sets it), else build/python.
PYPKG = os.environ.get('FCV_PYTHONPATH') or str(ROOT / 'build' / 'python')
sys.path.insert(0, PYPKG)


@pytest.fixture(scope='session')
def fcv():
    path = os.environ.get('FCV_BIN', str(ROOT / 'build' / 'fcv'))
    assert os.access(path, os.X_OK), 'fcv binary not found at %s (build first, or set FCV_BIN)' % path
    return path


@pytest.fixture(scope='session')
def fcv_bin(fcv):
    """The executable (for tests whose module namespace has the package fcv)."""
    return fcv


@pytest.fixture(scope='session')
def root():
    return ROOT


def run(*args, **kw):
    return subprocess.run([str(a) for a in args], capture_output=True, text=True, **kw)
