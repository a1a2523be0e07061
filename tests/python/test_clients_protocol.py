"""The two reference clients of the subprocess protocol (docs/external-methods.md §Subprocess protocol), driven by a
small pure-Python implementation of fcv's side of it: the Python client (clients/python/fcv_client.py) through
examples/python-gate/predicate.py, and the C++ client (include/fcv/client.hpp) through bench/external_client.cpp
compiled here. Hello bytes, the doc's byte-level example byte for byte, batch echoes over several sets, verdicts
against an exact per-quadruple reference, reported wrenches, FCVX on a failing callback, exit 0 after FCVE."""
import itertools
import os
import random
import select
import shutil
import struct
import subprocess
import sys
import tempfile
from fractions import Fraction as F

import numpy as np
import pytest

from conftest import ROOT

PREDICATE_PY = ROOT / 'examples' / 'python-gate' / 'predicate.py'
CLIENT_DIR = ROOT / 'clients' / 'python'
WAIT = 30  # seconds: the longest wait for one answer before the test fails (a hung client)


# ---------------------------------------------------------------------------------------------------------------
# fcv's side of the protocol


class ClientError(Exception):
    """The client answered FCVX."""


class Fcv:
    """fcv's end of the pipes to one client process."""

    def __init__(self, argv, env=None):
        self.err = tempfile.TemporaryFile()
        full = {k: v for k, v in os.environ.items() if k not in ('FCV_EXAMPLE_WORSE', 'FCV_CLIENT_DIR')}
        full.update(env or {})
        self.p = subprocess.Popen([str(a) for a in argv], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                  stderr=self.err, env=full)
        self.fd = self.p.stdout.fileno()

    def read(self, n):
        out = b''
        while len(out) < n:
            ready, _, _ = select.select([self.fd], [], [], WAIT)
            assert ready, 'client silent for %d s (%d of %d bytes)' % (WAIT, len(out), n)
            chunk = os.read(self.fd, n - len(out))
            assert chunk, 'client closed its stdout after %d of %d bytes; stderr: %s' % (len(out), n, self.stderr())
            out += chunk
        return out

    def stderr(self):
        self.err.seek(0)
        return self.err.read().decode('utf-8', 'replace')

    def send(self, data):
        self.p.stdin.write(data)
        self.p.stdin.flush()

    def tag(self, want):
        t = self.read(4)
        if t == b'FCVX' and want != b'FCVX':
            (k,) = struct.unpack('<I', self.read(4))
            raise ClientError(self.read(k).decode('utf-8'))
        assert t == want, (t, want)

    def hello(self):
        self.tag(b'FCVH')
        return struct.unpack('<IIII', self.read(16))

    def set(self, contacts, dim=2, mu=0.0):
        """Send one set; the reported wrenches (an (n, 3) array) or None."""
        c = np.ascontiguousarray(contacts, dtype='<f8').reshape(-1, 2 * dim)
        n = c.shape[0]
        self.send(b'FCVS' + struct.pack('<IIQd', dim, 0, n, mu) + c.tobytes())
        self.tag(b'FCVA')
        echo, w = struct.unpack('<QQ', self.read(16))
        assert echo == n and w in (0, n), (echo, w, n)
        return np.frombuffer(self.read(24 * w), dtype='<f8').reshape(w, 3) if w else None

    def batch(self, number, quads):
        q = np.ascontiguousarray(quads, dtype='<u4').reshape(-1, 4)
        self.send(b'FCVB' + struct.pack('<QQ', number, q.shape[0]) + q.tobytes())
        self.tag(b'FCVR')
        echo_number, echo_count = struct.unpack('<QQ', self.read(16))
        assert (echo_number, echo_count) == (number, q.shape[0])
        return np.frombuffer(self.read(q.shape[0]), dtype=np.uint8)

    def end(self):
        """FCVE: the client must exit 0 without writing anything more."""
        self.send(b'FCVE')
        self.p.stdin.close()
        rest = self.p.stdout.read()
        assert self.p.wait(WAIT) == 0, self.stderr()
        assert rest == b'', rest

    def error(self):
        """After FCVX: its message; the client must exit 1."""
        self.p.stdin.close()
        assert self.p.wait(WAIT) == 1, self.stderr()
        return self.p.returncode

    def close(self):
        if self.p.poll() is None:
            self.p.kill()
            self.p.wait()
        self.err.close()


@pytest.fixture
def drive():
    started = []

    def start(argv, env=None):
        f = Fcv(argv, env)
        started.append(f)
        return f

    yield start
    for f in started:
        f.close()


# ---------------------------------------------------------------------------------------------------------------
# the clients


def cxx(tmp_dir, source, name):
    assert shutil.which('g++'), 'g++ is required'
    exe = tmp_dir / name
    subprocess.run(['g++', '-O2', '-std=c++17', '-ffp-contract=off', '-Wall', '-Wextra', '-Werror',
                    '-I', str(ROOT / 'include'), str(source), '-o', str(exe)], check=True, capture_output=True)
    return exe


@pytest.fixture(scope='session')
def bench_client(tmp_path_factory):
    return cxx(tmp_path_factory.mktemp('client'), ROOT / 'bench' / 'external_client.cpp', 'external_client')


def py_script(tmp_path, body):
    """A Python client: `predicate` (examples/python-gate/predicate.py) and `fcv_client` imported, then body."""
    f = tmp_path / 'client.py'
    f.write_text('import sys\nsys.path.insert(0, %r)\nimport numpy as np\nimport predicate\nimport fcv_client\n%s\n'
                 % (str(PREDICATE_PY.parent), body))
    return [sys.executable, f]


CLIENTS = {
    # name -> (argv factory, reports wrenches)
    'python': lambda bench, tmp: ([sys.executable, PREDICATE_PY], True),
    'python-no-wrenches': lambda bench, tmp: (py_script(tmp, 'sys.exit(fcv_client.serve(planar=predicate.planar_fc))'),
                                              False),
    'cxx': lambda bench, tmp: ([bench], False),
    'cxx-wrenches': lambda bench, tmp: ([bench, '--wrenches'], True),
}


@pytest.fixture(params=sorted(CLIENTS))
def client(request, bench_client, tmp_path):
    return CLIENTS[request.param](bench_client, tmp_path)


# ---------------------------------------------------------------------------------------------------------------
# the exact reference


def wrench(c):
    px, py, nx, ny = (F(float(x)) for x in c)
    return nx, ny, px * ny - py * nx


def det3(a, b, c):
    return (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
            + a[2] * (b[0] * c[1] - b[1] * c[0]))


def reference(contacts, quads, strict=True):
    """Per quadruple, exactly: FC iff D0, -D1, D2, -D3 all > 0 or all < 0 (strict=False: >= 0 / <= 0)."""
    w = [wrench(c) for c in contacts]
    out = []
    for q in quads:
        w0, w1, w2, w3 = (w[int(i)] for i in q)
        c = [det3(w1, w2, w3), -det3(w0, w2, w3), det3(w0, w1, w3), -det3(w0, w1, w2)]
        if strict:
            out.append(int(all(x > 0 for x in c) or all(x < 0 for x in c)))
        else:
            out.append(int(all(x >= 0 for x in c) or all(x <= 0 for x in c)))
    return np.array(out, dtype=np.uint8)


def random_contacts(rng, n):
    """Small integer-valued contacts (points in [-3, 3]², normals in [-2, 2]² \\ 0): every float product and
    determinant the clients compute is exact, and degenerate (zero-cofactor) quadruples are frequent."""
    rows = []
    while len(rows) < n:
        nx, ny = rng.randint(-2, 2), rng.randint(-2, 2)
        if nx or ny:
            rows.append([rng.randint(-3, 3), rng.randint(-3, 3), nx, ny])
    return np.array(rows, dtype=np.float64)


def float_wrenches(contacts):
    c = np.asarray(contacts)
    return np.column_stack([c[:, 2], c[:, 3], c[:, 0] * c[:, 3] - c[:, 1] * c[:, 2]])


# The doc's example (§Byte-level example), its hex as printed there.
DOC_HELLO = bytes.fromhex('46 43 56 48  01 00 00 00  01 00 00 00  00 00 00 00  00 00 00 00')
DOC_SET_HEAD = bytes.fromhex('46 43 56 53  02 00 00 00  00 00 00 00  04 00 00 00 00 00 00 00'
                             '00 00 00 00 00 00 00 00'
                             '00 00 00 00 00 00 f0 bf  00 00 00 00 00 00 00 00'
                             '00 00 00 00 00 00 f0 3f  00 00 00 00 00 00 00 00')
DOC_SET_ANSWER = bytes.fromhex('46 43 56 41  04 00 00 00 00 00 00 00  00 00 00 00 00 00 00 00')
DOC_BATCH = bytes.fromhex('46 43 56 42  00 00 00 00 00 00 00 00  01 00 00 00 00 00 00 00'
                          '00 00 00 00  01 00 00 00  02 00 00 00  03 00 00 00')
DOC_ANSWER = bytes.fromhex('46 43 56 52  00 00 00 00 00 00 00 00  01 00 00 00 00 00 00 00  01')
# "three more contacts" of the square, one per side, inward unit normals. The doc does not give them; they cannot
# be the side midpoints (all four torques would be 0: not FC), so these are off-centre, as in docs/background.md.
SQUARE_REST = [[1, 0.5, -1, 0], [0.5, 1, 0, -1], [-0.5, -1, 0, 1]]
SQUARE = [[-1, 0, 1, 0]] + SQUARE_REST


# ---------------------------------------------------------------------------------------------------------------
# tests


def test_hello(drive, client):
    argv, reports = client
    f = drive(argv)
    assert f.hello() == (1, 1, 1 if reports else 0, 0)
    f.end()


@pytest.mark.parametrize('name', ['python-no-wrenches', 'cxx'])
def test_the_doc_byte_level_example_byte_for_byte(drive, bench_client, tmp_path, name):
    argv, _ = CLIENTS[name](bench_client, tmp_path)
    f = drive(argv)
    assert f.read(20) == DOC_HELLO
    rest = b''.join(struct.pack('<4d', *c) for c in SQUARE_REST)
    f.send(DOC_SET_HEAD + rest)
    assert f.read(len(DOC_SET_ANSWER)) == DOC_SET_ANSWER
    f.send(DOC_BATCH)
    assert f.read(len(DOC_ANSWER)) == DOC_ANSWER
    f.end()


def test_the_example_with_wrenches(drive, client):
    argv, reports = client
    f = drive(argv)
    f.hello()
    w = f.set(SQUARE)
    if reports:
        assert w.tolist() == [[1, 0, 0], [-1, 0, 0.5], [0, -1, -0.5], [0, 1, -0.5]]
    else:
        assert w is None
    assert f.batch(0, [[0, 1, 2, 3]]).tolist() == [1]
    f.end()


def test_side_midpoints_are_not_fc(drive, client):
    # the reading of the doc's "three more contacts" as the side midpoints: every torque is 0, rank 2, not FC
    f = drive(client[0])
    f.hello()
    f.set([[-1, 0, 1, 0], [1, 0, -1, 0], [0, -1, 0, 1], [0, 1, 0, -1]])
    assert f.batch(0, [[0, 1, 2, 3]]).tolist() == [0]
    f.end()


def test_batches_over_several_sets_match_the_exact_reference(drive, client):
    argv, reports = client
    rng = random.Random(20240611)
    f = drive(argv)
    f.hello()
    number = 0
    for n in (4, 9, 12, 7):
        contacts = random_contacts(rng, n)
        w = f.set(contacts)
        if reports:
            assert np.array_equal(w, float_wrenches(contacts))
        quads = np.array(list(itertools.combinations(range(n), 4)), dtype=np.uint32)
        want = reference(contacts, quads)
        got = []
        cuts = sorted(rng.sample(range(1, len(quads)), min(3, len(quads) - 1))) if len(quads) > 1 else []
        for part in np.split(quads, cuts) + [quads[:0]]:  # several batches, and an empty one
            v = f.batch(number, part)
            assert set(v.tolist()) <= {0, 1}
            got.append(v)
            number += 1
        assert np.array_equal(np.concatenate(got), want), n
    assert 0 < int(want.sum()) < len(want)
    f.end()


def test_a_full_batch(drive, client):
    # 65536 quadruples (the protocol's largest batch: the C++ client reads it past its buffer); exact reference
    # in int64 on the integer-valued inputs, and the per-quadruple one on a sample
    rng = random.Random(7)
    n = 40
    contacts = random_contacts(rng, n)
    quads = np.sort(np.array([rng.sample(range(n), 4) for _ in range(65536)], dtype=np.uint32), axis=1)
    c = contacts.astype(np.int64)
    w = np.column_stack([c[:, 2], c[:, 3], c[:, 0] * c[:, 3] - c[:, 1] * c[:, 2]])[quads.astype(np.int64)]

    def d(a, b, e):  # det3 in int64: exact
        return det3(w[:, a].T, w[:, b].T, w[:, e].T)

    cof = np.stack([d(1, 2, 3), -d(0, 2, 3), d(0, 1, 3), -d(0, 1, 2)], axis=1)
    want = ((cof > 0).all(axis=1) | (cof < 0).all(axis=1)).astype(np.uint8)
    assert np.array_equal(want[:500], reference(contacts, quads[:500]))
    f = drive(client[0])
    f.hello()
    f.set(contacts)
    assert np.array_equal(f.batch(0, quads), want)
    assert np.array_equal(f.batch(1, quads[::-1]), want[::-1])
    f.end()


def test_the_worse_switch_accepts_boundary_grasps(drive):
    rng = random.Random(3)
    contacts = random_contacts(rng, 10)
    quads = np.array(list(itertools.combinations(range(10), 4)), dtype=np.uint32)
    strict, loose = reference(contacts, quads), reference(contacts, quads, strict=False)
    assert (loose != strict).any()
    f = drive([sys.executable, PREDICATE_PY], env={'FCV_EXAMPLE_WORSE': '1'})
    f.hello()
    f.set(contacts)
    assert np.array_equal(f.batch(0, quads), loose)
    f.set([[-1, 0, 1, 0], [1, 0, -1, 0], [0, -1, 0, 1], [0, 1, 0, -1]])
    assert f.batch(1, [[0, 1, 2, 3]]).tolist() == [1]  # the flat square: every cofactor 0, accepted
    f.end()


def test_client_dir_override(drive, tmp_path):
    # FCV_CLIENT_DIR: predicate.py imports fcv_client from there
    (tmp_path / 'fcv_client.py').write_text((CLIENT_DIR / 'fcv_client.py').read_text()
                                            + '\nprint("fcv_client from the override", file=sys.stderr)\n')
    f = drive([sys.executable, PREDICATE_PY], env={'FCV_CLIENT_DIR': str(tmp_path)})
    f.hello()
    f.set(SQUARE)
    assert f.batch(0, [[0, 1, 2, 3]]).tolist() == [1]
    f.end()
    assert 'fcv_client from the override' in f.stderr()


def test_python_spatial_and_both_domains(drive, tmp_path):
    argv = py_script(tmp_path, '''
def spatial(contacts, mu, quads):
    assert contacts.shape[1] == 6 and quads.dtype == np.uint32
    return np.where(contacts[quads[:, 0], 5] > 0, 1, 2) if mu > 0.25 else np.zeros(len(quads), dtype=bool)
sys.exit(fcv_client.serve(planar=predicate.planar_fc, spatial=spatial))
''')
    f = drive(argv)
    assert f.hello() == (1, 3, 0, 0)
    rows = [[0, 0, -1, 0, 0, 1], [1, 0, 0, 0, 0, -1], [0, 1, 0, 0, 1, 0], [2, 2, 2, 1, 1, 1], [3, 0, 0, 0, 0, 1]]
    f.set(rows, dim=3, mu=0.5)
    assert f.batch(0, [[0, 1, 2, 3], [1, 2, 3, 4]]).tolist() == [1, 2]
    f.set(rows, dim=3, mu=0.1)
    assert f.batch(1, [[0, 1, 2, 3]]).tolist() == [0]
    f.set(SQUARE)
    assert f.batch(2, [[0, 1, 2, 3]]).tolist() == [1]
    f.end()


CXX_FAILING = r'''
#include <fcv/client.hpp>
#include <stdexcept>
#include <string>
int main(int argc, char** argv) {
  std::string mode = argc > 1 ? argv[1] : "";
  fcv::client::Options o;
  o.spatial = [&](const fcv::client::SetView& s, const uint32_t* q, size_t count, uint8_t* v) {
    if (mode == "throw") throw std::runtime_error("boom in batch");
    for (size_t i = 0; i < count; ++i) v[i] = s.mu > 0.25 ? (s.contact(q[4 * i])[5] > 0 ? 1 : 2) : 0;
    if (mode == "bad" && count) v[count - 1] = 7;
    if (mode == "unfilled" && count) v[0] = 0xff;
  };
  return fcv::client::serve(o);
}
'''


@pytest.fixture(scope='session')
def cxx_spatial(tmp_path_factory):
    d = tmp_path_factory.mktemp('spatial')
    (d / 'spatial.cpp').write_text(CXX_FAILING)
    return cxx(d, d / 'spatial.cpp', 'spatial')


def test_cxx_spatial(drive, cxx_spatial):
    f = drive([cxx_spatial])
    assert f.hello() == (1, 2, 0, 0)
    rows = [[0, 0, -1, 0, 0, 1], [1, 0, 0, 0, 0, -1], [0, 1, 0, 0, 1, 0], [2, 2, 2, 1, 1, 1], [3, 0, 0, 0, 0, 1]]
    f.set(rows, dim=3, mu=0.5)
    assert f.batch(0, [[0, 1, 2, 3], [1, 2, 3, 4]]).tolist() == [1, 2]
    f.set(rows, dim=3, mu=0.0)
    assert f.batch(1, [[0, 1, 2, 3]]).tolist() == [0]
    f.end()


def expect_fcvx(f, send, *words):
    """send() must be answered by FCVX whose message has every word; then the client exits 1."""
    with pytest.raises(ClientError) as e:
        send()
    for w in words:
        assert w in str(e.value), (w, str(e.value))
    f.error()
    return str(e.value)


@pytest.mark.parametrize('mode,words', [('throw', ['boom in batch']), ('bad', ['verdict 7', 'quadruple 1']),
                                        ('unfilled', ['verdict 255', 'quadruple 0'])])
def test_cxx_fcvx(drive, cxx_spatial, mode, words):
    f = drive([cxx_spatial, mode])
    f.hello()
    f.set([[0, 0, 0, 0, 0, 1]] * 4, dim=3, mu=0.5)
    expect_fcvx(f, lambda: f.batch(0, [[0, 1, 2, 3], [0, 1, 2, 3]]), *words)


@pytest.mark.parametrize('body,words', [
    ('raise RuntimeError("boom in batch")', ['RuntimeError', 'boom in batch']),
    ('return np.full(len(quads), 3)', ['verdict 3', 'quadruple 0']),
    ('return np.zeros(len(quads) + 1, dtype=np.uint8)', ['shape']),
    ('return np.ones(len(quads))', ['dtype float64']),
])
def test_python_fcvx(drive, tmp_path, body, words):
    argv = py_script(tmp_path, 'def bad(contacts, quads):\n    %s\nsys.exit(fcv_client.serve(planar=bad))' % body)
    f = drive(argv)
    f.hello()
    f.set(SQUARE)
    expect_fcvx(f, lambda: f.batch(0, [[0, 1, 2, 3]]), *words)
    if 'raise' in body:
        assert 'Traceback' in f.stderr()


def test_python_wrenches_callback_failing(drive, tmp_path):
    argv = py_script(tmp_path, 'def w(contacts):\n    raise ValueError("no wrenches today")\n'
                               'sys.exit(fcv_client.serve(planar=predicate.planar_fc, wrenches=w))')
    f = drive(argv)
    assert f.hello() == (1, 1, 1, 0)
    expect_fcvx(f, lambda: f.set(SQUARE), 'no wrenches today')


@pytest.mark.parametrize('name', ['python', 'cxx'])
def test_malformed_requests_are_fcvx(drive, bench_client, tmp_path, name):
    argv, _ = CLIENTS[name](bench_client, tmp_path)
    # a batch before any set; a contact index out of range; a set of a domain the client does not serve; a bad tag
    for send, words in [(lambda f: f.batch(0, [[0, 1, 2, 3]]), ['before any set']),
                        (lambda f: (f.set(SQUARE), f.batch(0, [[0, 1, 2, 4]])), ['n = 4']),
                        (lambda f: f.set([[0] * 6] * 4, dim=3, mu=0.5), ['spatial']),
                        (lambda f: (f.send(b'FCVQ'), f.tag(b'FCVR')), ['tag'])]:
        f = drive(argv)
        f.hello()
        expect_fcvx(f, lambda: send(f), *words)


@pytest.mark.parametrize('name', ['python', 'cxx'])
def test_eof_without_fcve_exits_1(drive, bench_client, tmp_path, name):
    argv, _ = CLIENTS[name](bench_client, tmp_path)
    f = drive(argv)
    f.hello()
    f.set(SQUARE)
    f.send(b'FCVB' + struct.pack('<QQ', 0, 2) + b'\0' * 20)  # 32 bytes announced, 20 sent
    f.p.stdin.close()
    assert f.p.wait(WAIT) == 1
    f = drive(argv)
    f.hello()
    f.p.stdin.close()
    assert f.p.wait(WAIT) == 1
    assert 'FCVE' in f.stderr()


def test_stray_print_goes_to_stderr(drive, tmp_path):
    argv = py_script(tmp_path, 'def fc(contacts, quads):\n    print("debugging", len(quads))\n'
                               '    return predicate.planar_fc(contacts, quads)\n'
                               'sys.exit(fcv_client.serve(planar=fc))')
    f = drive(argv)
    f.hello()
    f.set(SQUARE)
    assert f.batch(0, [[0, 1, 2, 3]]).tolist() == [1]
    f.end()
    assert 'debugging 1' in f.stderr()
