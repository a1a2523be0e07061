import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope='session')
def fcv():
    path = os.environ.get('FCV_BIN', str(ROOT / 'build' / 'fcv'))
    assert os.access(path, os.X_OK), 'fcv binary not found at %s (build first, or set FCV_BIN)' % path
    return path


@pytest.fixture(scope='session')
def root():
    return ROOT


def run(*args, **kw):
    return subprocess.run([str(a) for a in args], capture_output=True, text=True, **kw)
