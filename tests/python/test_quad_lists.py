"""Quadruple lists in both forms (docs/formats.md §Quadruple lists): `enumerate --format bin` holds exactly the
quadruples of the text form, `classify` reads either, scripts/fcv_verdicts.py reads the binary one, every defect of
a binary file is one `fcv: FILE:LINE:` line with exit 2; no ceiling on n for streaming enumerators; --max-memory."""
import struct
import sys

import numpy as np
import pytest

from conftest import ROOT, run

sys.path.insert(0, str(ROOT / 'scripts'))
import fcv_verdicts  # noqa: E402

HEX = ROOT / 'corpus' / '2d' / 'hexagon.contacts'


def text_quads(path):
    rows = [list(map(int, l.split())) for l in path.read_text().splitlines()]
    return np.array(rows, dtype=np.int64).reshape(-1, 4)


@pytest.mark.parametrize('method', ['findints', 'exact', 'qd'])  # a stream, a whole-set run, batches
def test_binary_enumeration_holds_the_text_one(fcv, tmp_path, method):
    t, b = tmp_path / 'q.txt', tmp_path / 'q.bin'
    f = ROOT / 'corpus' / '2d' / 'rectangle-tilted.contacts'
    r1 = run(fcv, 'enumerate', f, '--method', method, '--out', t, '--quiet')
    r2 = run(fcv, 'enumerate', f, '--method', method, '--out', b, '--format', 'bin', '--quiet')
    assert r1.returncode == 0 and r2.returncode == 0, r1.stderr + r2.stderr
    q = fcv_verdicts.read_quads(b)
    want = text_quads(t)
    assert q.n == 200 and q.quads.dtype == np.uint16 and len(want) > 1000
    assert np.array_equal(q.quads.astype(np.int64), want)
    assert r1.stderr.split(' written')[0] == r2.stderr.split(' written')[0]  # the same count said
    head = b.read_bytes()[:32]
    assert head[:8] == b'FCVQUAD1' and struct.unpack('<IIQQ', head[8:]) == (1, 2, 200, len(want))


def test_binary_indices_above_255_keep_their_high_byte(fcv, tmp_path):
    # 300 contacts: indices 256…299 need both bytes of each 2-byte index
    obj = tmp_path / 'big'
    assert run(sys.executable, ROOT / 'scripts' / 'gen_corpus_2d.py', '--count', 300, obj).returncode == 0
    t, b = tmp_path / 'q.txt', tmp_path / 'q.bin'
    f = obj / 'hexagon.contacts'
    assert run(fcv, 'enumerate', f, '--method', 'findints', '--out', t, '--quiet').returncode == 0
    assert run(fcv, 'enumerate', f, '--method', 'findints', '--out', b, '--format', 'bin', '--quiet').returncode == 0
    q = fcv_verdicts.read_quads(b).quads
    data = t.read_bytes()
    assert len(q) == data.count(b'\n')
    tail = data[-4000000:].split(b'\n', 1)[1].decode().split()  # the last rows: large i, j, k, l
    want = np.array(tail, dtype=np.int64).reshape(-1, 4)
    assert int(want.max()) >= 256
    assert np.array_equal(q[-len(want):].astype(np.int64), want)


def test_classify_reads_both_forms_alike(fcv, tmp_path):
    t, b = tmp_path / 'q.txt', tmp_path / 'q.bin'
    assert run(fcv, 'enumerate', HEX, '--method', 'findints', '--out', t, '--quiet').returncode == 0
    assert run(fcv, 'enumerate', HEX, '--method', 'findints', '--out', b, '--format', 'bin', '--quiet').returncode == 0
    small_t, small_b = tmp_path / 's.txt', tmp_path / 's.bin'
    rows = t.read_text().splitlines()[::5000]
    small_t.write_text('\n'.join(rows) + '\n')
    q = np.array([list(map(int, r.split())) for r in rows], dtype='<u2')
    small_b.write_bytes(b'FCVQUAD1' + struct.pack('<IIQQ', 1, 2, 200, len(q)) + q.tobytes())
    a = run(fcv, 'classify', HEX, '--method', 'exact', '--quads', small_t)
    c = run(fcv, 'classify', HEX, '--method', 'exact', '--quads', small_b)
    assert a.returncode == 0 and c.returncode == 0, a.stderr + c.stderr
    assert a.stdout == c.stdout and len(a.stdout.splitlines()) == len(rows)


def binary(tmp_path, name, n=200, count=None, quads=((0, 1, 2, 3),), width=2, version=1, extra=b''):
    q = np.array(quads, dtype='<u%d' % width).reshape(-1, 4)
    p = tmp_path / name
    p.write_bytes(b'FCVQUAD1' + struct.pack('<IIQQ', version, width, n, len(q) if count is None else count)
                  + q.tobytes() + extra)
    return p


def test_defects_of_a_binary_list_are_one_line_each(fcv, tmp_path):
    cases = [
        (binary(tmp_path, 'v.bin', version=2), ':0: binary quadruple list: unknown version 2'),
        (binary(tmp_path, 'w.bin', n=100), ':0: binary quadruple list written for n = 100'),
        (binary(tmp_path, 'i.bin', count=2 ** 64 - 1), ':0: binary quadruple list is incomplete'),
        (binary(tmp_path, 's.bin', count=3), ':2: binary quadruple list: 3 quadruples announced, 1 present'),
        (binary(tmp_path, 'o.bin', quads=((0, 1, 2, 3), (1, 2, 3, 200))), ':2: index 200 out of range (n = 200)'),
        (binary(tmp_path, 'u.bin', quads=((3, 2, 1, 0),)), ':1: indices must satisfy i < j < k < l'),
        (binary(tmp_path, 't.bin', extra=b'\0'), ':2: binary quadruple list: bytes after the announced 1'),
    ]
    short = tmp_path / 'h.bin'
    short.write_bytes(b'FCVQUAD1\x01\x00')
    cases.append((short, ':0: binary quadruple list: header cut short'))
    w3 = tmp_path / 'w3.bin'
    w3.write_bytes(b'FCVQUAD1' + struct.pack('<IIQQ', 1, 3, 200, 0))
    cases.append((w3, ':0: binary quadruple list: index width 3 (2 or 4)'))
    for path, said in cases:
        r = run(fcv, 'classify', HEX, '--method', 'exact', '--quads', path)
        assert r.returncode == 2, (path.name, r.stderr)
        assert r.stderr.count('\n') == 1 and r.stderr.startswith('fcv: ' + str(path) + said), (path.name, r.stderr)
    with pytest.raises(fcv_verdicts.FormatError):
        fcv_verdicts.read_quads(binary(tmp_path, 'p.bin', count=5))
    good = binary(tmp_path, 'g.bin', quads=((0, 1, 2, 3), (4, 5, 6, 7)))
    r = run(fcv, 'classify', HEX, '--method', 'exact', '--quads', good)
    assert r.returncode == 0 and len(r.stdout.splitlines()) == 2


def test_enumerate_use_errors(fcv, tmp_path):
    r = run(fcv, 'enumerate', HEX, '--method', 'findints', '--out', tmp_path / 'x', '--format', 'csv')
    assert r.returncode == 2 and "--format is text or bin" in r.stderr
    r = run(fcv, 'enumerate', HEX, '--method', 'findints', '--out', tmp_path / 'no' / 'such' / 'dir' / 'x')
    assert r.returncode == 2 and r.stderr.count('\n') == 1 and 'cannot write file' in r.stderr


def test_streaming_enumeration_has_no_ceiling_on_n(fcv, tmp_path):
    # 570 contacts: C(570, 4) = 4.35e9 quadruples, above the old all-quadruple ceiling of 4e9; FINDINTS streams them
    obj = tmp_path / 'big'
    assert run(sys.executable, ROOT / 'scripts' / 'gen_corpus_2d.py', '--count', 570, obj).returncode == 0
    r = run(fcv, 'enumerate', obj / 'circle.contacts', '--method', 'findints', '--out', '/dev/null', '--format', 'bin',
            '--quiet')
    assert r.returncode == 0, r.stderr
    assert 'FC quadruples of 4352184270 written' in r.stderr


def test_max_memory_refuses_before_the_run_and_says_how_much(fcv, tmp_path):
    # a compare runs in chunks that fit (docs/sharding.md); what cannot fit is refused before any work
    r = run(fcv, 'compare', HEX, '--methods', 'findints,naive', '--max-memory', '1M', '--quiet')
    assert r.returncode == 2 and r.stderr.count('\n') == 1, r.stderr
    assert '64684950 quadruples' in r.stderr and 'more than --max-memory 1.0 MiB' in r.stderr
    r = run(fcv, 'enumerate', HEX, '--method', 'exact', '--out', tmp_path / 'x', '--max-memory', '2M', '--quiet')
    assert r.returncode == 2 and 'one verdict vector of them takes' in r.stderr, r.stderr
    r = run(fcv, 'compare', HEX, '--methods', 'findints', '--max-memory', 'lots', '--quiet')
    assert r.returncode == 2 and "'lots' is not a size" in r.stderr
    r = run(fcv, 'compare', HEX, '--methods', 'findints', '--max-memory', '1G', '--quiet')
    assert r.returncode == 0, r.stderr


def subset(tmp_path, src, count):
    """`count` contacts spread over a corpus file (every k-th), as a contacts file of its own."""
    lines = src.read_text().splitlines()
    head = [l for l in lines if not l.startswith('count ') and not l[:1] in '0123456789-' and not l.startswith('0x')
            and not l.startswith('-0x')]
    rows = [l for l in lines if l.startswith('0x') or l.startswith('-0x')]
    rows = rows[::len(rows) // count][:count]
    p = tmp_path / ('%s-%d.contacts' % (src.stem, count))
    p.write_text('\n'.join(head + ['count %d' % count] + rows) + '\n')
    return p


@pytest.mark.parametrize('method', ['findints', 'findints-exact', 'exact', 'qd'])
def test_shards_concatenate_to_the_whole_enumeration(fcv, tmp_path, method):
    f = subset(tmp_path, HEX, 60)
    whole = tmp_path / 'whole.txt'
    r = run(fcv, 'enumerate', f, '--method', method, '--out', whole, '--quiet')
    assert r.returncode == 0, r.stderr
    assert len(whole.read_text().splitlines()) > 1000
    for n in (1, 2, 7, 64):
        parts = []
        for k in range(n):
            p = tmp_path / ('part-%d-%d.txt' % (n, k))
            r = run(fcv, 'enumerate', f, '--method', method, '--out', p, '--shard', '%d/%d' % (k, n), '--quiet')
            assert r.returncode == 0, r.stderr
            assert n == 1 or '(shard %d/%d)' % (k, n) in r.stderr
            parts.append(p.read_bytes())
        assert b''.join(parts) == whole.read_bytes(), (method, n)
        if n == 7:
            assert sum(1 for x in parts if x) >= 4  # the work is spread, not all in one shard


def test_shard_use_errors(fcv, tmp_path):
    for bad in ('3/3', '1/0', 'x', '1/2/3', '-1/2', '2'):
        r = run(fcv, 'enumerate', HEX, '--method', 'findints', '--out', tmp_path / 'x', '--shard', bad)
        assert r.returncode == 2 and '--shard is K/N' in r.stderr, (bad, r.stderr)
