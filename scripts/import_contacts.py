#!/usr/bin/env python3
"""fcv import: bring contacts from a CSV table, a NumPy array or a triangle/polygon mesh into a contacts file
(docs/formats.md §Contacts), written exactly as fcv writes one (§What fcv writes).

usage: import_contacts.py FILE --out OUT [--count N] [--seed S] [--mu X] [--object NAME]

The kind of FILE is its extension (case-insensitive):

- .csv  rows 'px,py,nx,ny' (dim 2) or 'px,py,pz,nx,ny,nz' (dim 3), fields separated by commas; '#' starts a
        comment; blank lines are skipped; an optional first line of column names (a line none of whose fields is a
        number) is skipped. Numbers are read as fcv reads them (decimals rounded to nearest, hex floats exact) and
        kept bit for bit; normals are NOT normalised.
- .npy  an (n, 4) or (n, 6) array of float64 (float32 and float16 are converted exactly), numpy.load with
        allow_pickle=False; the doubles are kept bit for bit.
- .off  OFF mesh (also COFF, NOFF, CNOFF, ST...: the first three numbers of a vertex line are its coordinates;
        numbers after a face's indices, its colour, are ignored).
- .obj  Wavefront OBJ: 'v x y z [w]' (or 'v x y z r g b') and 'f' / 'fo' lines with 'i', 'i/t', 'i//n' or
        'i/t/n' references, 1-based, negative ones counted back from the last vertex read; '\\' continues a line;
        every other statement is ignored.

CSV and NPY: every row is a contact; --count N keeps N of them, chosen as model/sample.hpp's subsample does
(Fisher-Yates by SplitMix64(S), the first N kept, in file order); default all rows.

Meshes (dim 3): vertex decimals are read as exact rationals (hex floats as their doubles), vertices with equal
coordinates are merged, repeated consecutive vertices of a face dropped; the surface must be closed and consistently
oriented (every edge used once in each direction). The orientation is taken from the signed volume (faces reversed
when it is negative). A planar face is sampled as it stands (non-convex ones too; it must be simple), a non-planar
one as the fan of triangles from its first vertex. --count N contacts are drawn with SplitMix64(S) by the sampler of
the 3D corpus (scripts/surface_sampler.py): face by area, point uniform on it, normal minus the outward unit normal
of its face (inward, unit up to rounding), computed in mpmath at 256 bits and rounded once to nearest.

--seed S: 0 <= S < 2^64, default 1. --mu X: the friction coefficient, a number as fcv reads it, finite and >= 0;
required for dim 3, must be 0 (the default) for dim 2. --object NAME: default the file's name without its extension
(characters outside [A-Za-z0-9_.-] replaced by '_'). OUT is written atomically (a temporary file in OUT's directory,
then renamed). Every error is one line 'fcv: FILE:LINE: message' on stderr (LINE 0 when no line applies) and exit 2.
"""
import math
import os
import re
import sys
import tempfile
from fractions import Fraction

from corpus_common import cross, dot, hexa, vector_area
from surface_sampler import (PREC, SplitMix64, is_planar, is_simple, polyhedron_sampler, subsample_indices)

MIN_COUNT, MAX_COUNT = 4, 100000
MAX_SEED = (1 << 64) - 1
USAGE = 'usage: fcv import FILE --out OUT [--count N] [--seed S] [--mu X] [--object NAME]'
OPTIONS = ('--out', '--count', '--seed', '--mu', '--object')
KINDS = {'.csv': 'CSV', '.npy': 'NPY', '.off': 'OFF', '.obj': 'OBJ'}

NUMBER_CHARS = frozenset('0123456789abcdefABCDEFxXpP.+-')
DECIMAL = re.compile(r'[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE]([+-]?[0-9]+))?\Z')
HEXFLOAT = re.compile(r'[+-]?0[xX](?:[0-9a-fA-F]+\.?[0-9a-fA-F]*|\.[0-9a-fA-F]+)(?:[pP][+-]?[0-9]+)?\Z')
NONFINITE = re.compile(r'[+-]?(?:inf|infinity|nan)\Z', re.IGNORECASE)
NAME = re.compile(r'[A-Za-z0-9_.-]{1,200}\Z')
INTEGER = re.compile(r'[0-9]+\Z')
OBJ_REF = re.compile(r'([+-]?[0-9]+)(?:/([+-]?[0-9]*)(?:/([+-]?[0-9]*))?)?\Z')


class Failure(Exception):
    def __init__(self, file, line, message):
        super().__init__(message)
        self.file, self.line, self.message = file, line, message


def printable(s):
    """A token as fcv shows it in a message: at most 40 characters, other bytes as \\xNN, '...' when cut."""
    out = ''.join(c if 0x20 <= ord(c) < 0x7f else '\\x%02x' % (ord(c) & 0xff) for c in s[:40])
    return out + ('...' if len(s) > 40 else '')


def parse_double(tok):
    """tok read as fcv reads a number (model/contacts_io.cpp parse_double: C99 strtod on the number characters,
    finite): returns the double, or raises ValueError(why)."""
    if NONFINITE.match(tok):
        raise ValueError("non-finite number '%s'" % printable(tok))
    if not tok or len(tok) > 400 or not NUMBER_CHARS.issuperset(tok):
        raise ValueError("bad number '%s'" % printable(tok))
    if DECIMAL.match(tok):
        x = float(tok)  # correctly rounded, like glibc's strtod
    elif HEXFLOAT.match(tok):
        try:
            x = float.fromhex(tok)  # exact when it fits, else rounded to nearest
        except OverflowError:
            x = math.inf
    else:
        raise ValueError("bad number '%s'" % printable(tok))
    if not math.isfinite(x):
        raise ValueError("number out of range '%s'" % printable(tok))
    return x


def parse_exact(tok):
    """A mesh coordinate: a decimal as the exact rational it spells, a hex float as its double (range as
    parse_double). A decimal with an exponent beyond +-1200 is taken as its double (0 or near it)."""
    x = parse_double(tok)
    m = DECIMAL.match(tok)
    if m and (m.group(1) is None or abs(int(m.group(1))) <= 1200):
        return Fraction(tok)
    return Fraction(x)


def is_number(tok):
    try:
        parse_double(tok)
    except ValueError as e:
        return str(e).startswith(('non-finite', 'number out of range'))
    return True


# ---------------------------------------------------------------------------------------------------------------
# Reading

def read_bytes(path):
    try:
        with open(path, 'rb') as f:
            return f.read()
    except OSError:
        raise Failure(path, 0, 'cannot open file') from None


def text_lines(path):
    """(line number, line) of a text file; bytes taken one for one (latin-1), so anything outside ASCII shows up
    as a bad token, never as a decoding error."""
    data = read_bytes(path).decode('latin-1')
    out = []
    for no, line in enumerate(data.split('\n'), 1):
        if '\0' in line:
            raise Failure(path, no, 'NUL byte in text')
        out.append((no, line))
    return out


def check_row(path, line, values, dim, where=''):
    if not all(math.isfinite(v) for v in values):
        raise Failure(path, line, where + 'non-finite number')
    if all(v == 0 for v in values[dim:]):
        raise Failure(path, line, where + 'zero normal')


def read_csv(path):
    """[(line, values)], dim."""
    rows, ncols, seen = [], None, False
    for no, line in text_lines(path):
        line = line.split('#', 1)[0]
        if not line.strip(' \t\r\f\v'):
            continue
        fields = [f.strip(' \t\r\f\v') for f in line.split(',')]
        first, seen = not seen, True
        if first and not any(is_number(f) for f in fields):  # a line of column names
            if len(fields) not in (4, 6):
                raise Failure(path, no, 'header has %d columns, expected 4 (px,py,nx,ny) or 6 (px,py,pz,nx,ny,nz)'
                              % len(fields))
            ncols = len(fields)
            continue
        if ncols is None:
            if len(fields) not in (4, 6):
                raise Failure(path, no, 'row has %d field%s, expected 4 (px,py,nx,ny) or 6 (px,py,pz,nx,ny,nz) '
                              'separated by commas' % (len(fields), '' if len(fields) == 1 else 's'))
            ncols = len(fields)
        elif len(fields) != ncols:
            raise Failure(path, no, 'row has %d field%s, dim %d needs %d'
                          % (len(fields), '' if len(fields) == 1 else 's', ncols // 2, ncols))
        values = []
        for f in fields:
            try:
                values.append(parse_double(f))
            except ValueError as e:
                raise Failure(path, no, str(e)) from None
        check_row(path, no, values, ncols // 2)
        rows.append((no, values))
    if not rows:
        raise Failure(path, 0, 'no contact rows in the file')
    return rows, ncols // 2


def read_npy(path):
    read_bytes(path)  # 'cannot open file' before numpy has its say
    import numpy as np
    try:
        a = np.load(path, allow_pickle=False)
    except Exception as e:  # numpy raises ValueError, OSError, EOFError, ... on a malformed file
        why = (str(e).splitlines() or [type(e).__name__])[0]
        raise Failure(path, 0, 'not a NumPy .npy array: %s' % printable_long(why)) from None
    if not isinstance(a, np.ndarray):
        if hasattr(a, 'close'):
            a.close()
        raise Failure(path, 0, 'not a NumPy .npy array (an .npz archive?)')
    if a.dtype.kind != 'f' or a.dtype.itemsize > 8:
        raise Failure(path, 0, 'array of dtype %s, expected float64 or float32' % printable_long(str(a.dtype)))
    if a.ndim != 2 or a.shape[1] not in (4, 6):
        raise Failure(path, 0, 'array of shape %s, expected (n, 4) (dim 2) or (n, 6) (dim 3)' % (tuple(a.shape),))
    dim = a.shape[1] // 2
    rows = a.astype(np.float64).tolist()  # exact: float32 and float16 are subsets of float64
    for k, r in enumerate(rows):
        check_row(path, 0, r, dim, 'row %d: ' % k)
    if not rows:
        raise Failure(path, 0, 'no contact rows in the array')
    return [(0, r) for r in rows], dim


def printable_long(s):
    return ''.join(c if 0x20 <= ord(c) < 0x7f else '\\x%02x' % (ord(c) & 0xff) for c in s[:200]) + \
        ('...' if len(s) > 200 else '')


def mesh_number(path, no, tok):
    try:
        return parse_exact(tok)
    except ValueError as e:
        raise Failure(path, no, str(e)) from None


def read_off(path):
    """(vertices, [(face, line)], label): vertices as Fraction triples, faces as 0-based index tuples."""
    lines = []
    for no, line in text_lines(path):
        tok = line.split('#', 1)[0].split()
        if tok:
            lines.append((no, tok))
    if not lines:
        raise Failure(path, 0, "empty file: expected the header line 'OFF'")
    no, tok = lines[0]
    head = tok[0]
    if not head.endswith('OFF'):
        raise Failure(path, no, "expected the header line 'OFF', got '%s'" % printable(head))
    if not re.match(r'(?:ST)?C?N?OFF\Z', head):
        raise Failure(path, no, "unsupported OFF variant '%s' (OFF, COFF, NOFF, CNOFF and their ST forms are read)"
                      % printable(head))
    plain = head == 'OFF'
    if tok[1:2] == ['BINARY']:
        raise Failure(path, no, 'binary OFF is not supported')
    rest = lines[1:]
    if len(tok) > 1:
        counts_no, counts = no, tok[1:]
    elif rest:
        (counts_no, counts), rest = rest[0], rest[1:]
    else:
        raise Failure(path, 0, "unexpected end of file: missing the counts line 'VERTICES FACES EDGES'")
    if len(counts) not in (2, 3) or not all(INTEGER.match(t) for t in counts):
        raise Failure(path, counts_no, "expected the counts line 'VERTICES FACES EDGES'")
    nv, nf = int(counts[0]), int(counts[1])
    if len(rest) < nv + nf:
        raise Failure(path, 0, 'unexpected end of file: %d vertices and %d faces announced, %d data lines found'
                      % (nv, nf, len(rest)))
    if len(rest) > nv + nf:
        raise Failure(path, rest[nv + nf][0], 'data after the last face (%d vertices and %d faces announced)'
                      % (nv, nf))
    verts = []
    for no, tok in rest[:nv]:
        if len(tok) < 3 or (plain and len(tok) != 3):
            raise Failure(path, no, "a vertex line needs 3 numbers 'x y z', got %d" % len(tok))
        vals = [mesh_number(path, no, t) for t in tok]
        verts.append(tuple(vals[:3]))
    faces = []
    for no, tok in rest[nv:]:
        if not INTEGER.match(tok[0]):
            raise Failure(path, no, "a face line starts with its vertex count, got '%s'" % printable(tok[0]))
        k = int(tok[0])
        if k < 3:
            raise Failure(path, no, 'a face needs at least 3 vertices, got %d' % k)
        if len(tok) < k + 1:
            raise Failure(path, no, 'face announces %d vertices but lists %d' % (k, len(tok) - 1))
        idx = []
        for t in tok[1:k + 1]:
            if not INTEGER.match(t):
                raise Failure(path, no, "bad vertex index '%s'" % printable(t))
            if int(t) >= nv:
                raise Failure(path, no, 'vertex index %s out of range (%d vertices)' % (t, nv))
            idx.append(int(t))
        for t in tok[k + 1:]:  # the face's colour
            mesh_number(path, no, t)
        faces.append((tuple(idx), no))
    return verts, faces, lambda i: '%d' % i


def read_obj(path):
    verts, faces, pending = [], [], []
    logical, start, acc = [], None, ''
    for no, line in text_lines(path):
        line = line.split('#', 1)[0].rstrip(' \t\r\f\v')
        if start is None:
            start = no
        if line.endswith('\\'):
            acc += line[:-1] + ' '
            continue
        logical.append((start, acc + line))
        start, acc = None, ''
    if start is not None:
        logical.append((start, acc))
    for no, line in logical:
        tok = line.split()
        if not tok:
            continue
        if tok[0] == 'v':
            if not 3 <= len(tok) - 1 <= 7:
                raise Failure(path, no, "a 'v' line needs 3 coordinates ('v x y z [w]'), got %d numbers"
                              % (len(tok) - 1))
            vals = [mesh_number(path, no, t) for t in tok[1:]]
            verts.append(tuple(vals[:3]))
        elif tok[0] in ('f', 'fo'):
            if len(tok) < 4:
                raise Failure(path, no, 'a face needs at least 3 vertices, got %d' % (len(tok) - 1))
            idx = []
            for t in tok[1:]:
                m = OBJ_REF.match(t)
                if not m or any(g in ('+', '-') for g in m.groups()[1:]):
                    raise Failure(path, no, "bad face vertex '%s' (expected i, i/t, i//n or i/t/n)" % printable(t))
                i = int(m.group(1))
                if i == 0:
                    raise Failure(path, no, 'vertex index 0 (OBJ indices start at 1)')
                if i < 0:
                    if -i > len(verts):
                        raise Failure(path, no, 'vertex index %d out of range (%d vertices so far)' % (i, len(verts)))
                    i = len(verts) + i
                else:
                    i -= 1
                    pending.append((i, no))
                idx.append(i)
            faces.append((tuple(idx), no))
    for i, no in pending:  # positive indices may name vertices listed later
        if i >= len(verts):
            raise Failure(path, no, 'vertex index %d out of range (%d vertices)' % (i + 1, len(verts)))
    return verts, faces, lambda i: '%d' % (i + 1)


# ---------------------------------------------------------------------------------------------------------------
# Meshes

def prepare_mesh(path, verts, faces, label):
    """Checks a mesh and returns (pieces, vector_areas, info): pieces are the index tuples the sampler draws from
    (planar faces whole, non-planar ones fanned), counter-clockwise from outside, vector_areas their exact (V, V.V)
    for surface_sampler.polyhedron_sampler. The exact geometry runs on the vertices scaled by the least common
    denominator D of their coordinates (integers: much faster than Fractions, and every test here is unchanged by a
    positive scale); V = V_int / D^2 exactly."""
    if not faces:
        raise Failure(path, 0, 'the mesh has no faces')
    den = 1
    for d in set(c.denominator for v in verts for c in v):
        den = math.lcm(den, d)
    W = [tuple(c.numerator * (den // c.denominator) for c in v) for v in verts]
    rep, canon = [], {}
    for i, v in enumerate(W):  # weld equal vertices: the first of them stands for all
        rep.append(canon.setdefault(v, i))
    cleaned = []
    for f, no in faces:
        g = [rep[i] for i in f]
        h = [g[k] for k in range(len(g)) if g[k] != g[k - 1]]
        if len(h) < 3:
            continue  # fewer than three distinct corners: no area, no edges
        if len(set(h)) != len(h):
            raise Failure(path, no, 'face repeats vertex %s' % label(next(i for i in h if h.count(i) > 1)))
        cleaned.append((tuple(h), no))
    pieces, fanned = [], 0
    zero = (0, 0, 0)
    for h, no in cleaned:
        poly = [W[i] for i in h]
        vec = vector_area(poly)
        if vec != zero and (len(h) == 3 or is_planar(poly, vec)):
            if len(h) > 3 and not is_simple(poly, vec):
                raise Failure(path, no, 'face is not a simple polygon (edges cross or fold back)')
            pieces.append((h, vec))
            continue
        tris = [(h[0], h[k], h[k + 1]) for k in range(1, len(h) - 1)]
        tris = [(t, vector_area([W[i] for i in t])) for t in tris]
        tris = [(t, v) for t, v in tris if v != zero]
        if vec == zero and tris:
            raise Failure(path, no, 'face is not a simple polygon (its vector area is zero but it is not flat)')
        if len(h) > 3 and tris:
            fanned += 1
        pieces.extend(tris)
    if not pieces:
        raise Failure(path, 0, 'degenerate mesh: zero area')
    edges = {}
    for h, no in cleaned:
        for k in range(len(h)):
            e = (h[k], h[(k + 1) % len(h)])
            if e in edges:
                raise Failure(path, no, 'edge %s->%s is used twice in the same direction (faces not consistently '
                              'oriented, or more than two faces meet at an edge)' % (label(e[0]), label(e[1])))
            edges[e] = no
    for (a, b), no in edges.items():
        if (b, a) not in edges:
            raise Failure(path, no, 'the mesh is not closed: edge %s->%s has no opposite edge %s->%s (inward normals '
                          'need a closed surface)' % (label(a), label(b), label(b), label(a)))
    volume6 = 0
    for h, _ in cleaned:
        p = [W[i] for i in h]
        for k in range(1, len(p) - 1):
            volume6 += dot(p[0], cross(p[k], p[k + 1]))
    if volume6 == 0:
        raise Failure(path, 0, 'the mesh encloses no volume (signed volume 0): inside and outside are undefined')
    flipped = volume6 < 0
    if flipped:  # reversing a polygon negates its vector area
        pieces = [((h[0],) + tuple(reversed(h[1:])), tuple(-c for c in v)) for h, v in pieces]
    d2 = den * den
    areas = [(tuple(Fraction(c, d2) for c in v), Fraction(dot(v, v), d2 * d2)) for _, v in pieces]
    return [h for h, _ in pieces], areas, {
        'faces': len(faces), 'pieces': len(pieces), 'fanned': fanned, 'flipped': flipped, 'vertices': len(verts),
        'welded': len(verts) - len(canon)}


def sample_mesh(pieces, areas, verts, count, seed):
    from mpmath import mp
    from corpus_common import dbl
    mp.prec = PREC
    sampler = polyhedron_sampler(verts, pieces, rotate=True, vector_areas=areas)
    rng = SplitMix64(seed)
    rows = []
    for _ in range(count):
        p, n = sampler(rng)
        rows.append([dbl(v) for v in p + n])
    return rows


# ---------------------------------------------------------------------------------------------------------------
# Command line

def parse_args(argv):
    """(file, options, first usage error or None)."""
    file, opts, error = None, {}, None
    args = list(argv)
    i = 0
    positional_only = False
    while i < len(args):
        a = args[i]
        i += 1
        if not positional_only and a == '--':
            positional_only = True
            continue
        if not positional_only and a.startswith('-') and a != '-':
            name, eq, value = a.partition('=')
            if name not in OPTIONS:
                error = error or "unknown option '%s'" % printable(a)
                continue
            if not eq:
                if i >= len(args):
                    error = error or '%s needs a value' % name
                    continue
                value = args[i]
                i += 1
            if name in opts:
                error = error or '%s given twice' % name
            opts[name] = value
            continue
        if file is not None:
            error = error or "one FILE only, got '%s' and '%s'" % (printable(file), printable(a))
            continue
        file = a
    return file, opts, error


def whole(path, name, text, limit):
    if not INTEGER.match(text) or len(text) > 20 or int(text) > limit:
        raise Failure(path, 0, "%s: bad whole number '%s' (0 to %d)" % (name, printable(text), limit))
    return int(text)


def describe(path):
    base = os.path.basename(path)
    return printable_long(base).replace("'", "\\x27")


def default_object(path):
    stem = os.path.splitext(os.path.basename(path))[0]
    name = re.sub(r'[^A-Za-z0-9_.-]', '_', stem)[:200]
    return name or 'imported'


def render(comments, obj, dim, mu, rows):
    lines = ['# ' + c for c in comments]
    lines += ['fcv-contacts 1', 'object ' + obj, 'dim %d' % dim, 'mu ' + hexa(mu), 'count %d' % len(rows)]
    lines += [' '.join(hexa(x) for x in r) for r in rows]
    return ('\n'.join(lines) + '\n').encode('ascii')


def write_atomic(out, data):
    directory = os.path.dirname(out) or '.'
    try:
        fd, tmp = tempfile.mkstemp(prefix='.' + os.path.basename(out)[:100] + '.', suffix='.tmp', dir=directory)
    except OSError:
        raise Failure(out, 0, 'cannot write file') from None
    try:
        with os.fdopen(fd, 'wb') as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, out)
    except OSError:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise Failure(out, 0, 'cannot write file') from None


def run(argv):
    file, opts, error = parse_args(argv)
    if file is None:
        raise Failure(None, 0, (error + '; ' if error else 'missing FILE; ') + USAGE)
    if error:
        raise Failure(file, 0, error)
    if '--out' not in opts:
        raise Failure(file, 0, 'missing --out OUT')
    out = opts['--out']
    count = None
    if '--count' in opts:
        count = whole(file, '--count', opts['--count'], 10 ** 9)
        if count < MIN_COUNT:
            raise Failure(file, 0, '--count %d: at least %d contacts are needed' % (count, MIN_COUNT))
        if count > MAX_COUNT:
            raise Failure(file, 0, '--count %d is too large (at most %d)' % (count, MAX_COUNT))
    seed = whole(file, '--seed', opts['--seed'], MAX_SEED) if '--seed' in opts else 1
    mu = None
    if '--mu' in opts:
        try:
            mu = parse_double(opts['--mu'])
        except ValueError as e:
            raise Failure(file, 0, '--mu: %s' % e) from None
        if mu < 0:
            raise Failure(file, 0, '--mu must be >= 0')
    obj = opts.get('--object', default_object(file))
    if not NAME.match(obj):
        raise Failure(file, 0, "bad object name '%s' (allowed: [A-Za-z0-9_.-]+, at most 200 characters)"
                      % printable(obj))
    ext = os.path.splitext(file)[1].lower()
    kind = KINDS.get(ext)
    if kind is None:
        raise Failure(file, 0, "unknown extension '%s' (expected .csv, .npy, .off or .obj)" % printable(ext))

    source = "'%s'" % describe(file)
    if kind in ('CSV', 'NPY'):
        rows, dim = read_csv(file) if kind == 'CSV' else read_npy(file)
        total = len(rows)
        if count is None:
            if total < MIN_COUNT:
                raise Failure(file, 0, '%d contact%s: at least %d are needed'
                              % (total, '' if total == 1 else 's', MIN_COUNT))
            if total > MAX_COUNT:
                raise Failure(file, 0, '%d contacts: a contacts file holds at most %d (give --count N to subsample)'
                              % (total, MAX_COUNT))
            chosen = list(range(total))
            how = 'all %d rows, in file order' % total
        else:
            if count > total:
                raise Failure(file, 0, '--count %d exceeds the %d contacts of the file' % (count, total))
            chosen = subsample_indices(total, count, seed)
            how = ('%d of %d rows, chosen as model/sample.hpp subsample does (Fisher-Yates by SplitMix64(%d)), in file '
                   'order' % (count, total, seed)) if count < total else 'all %d rows, in file order' % total
        comments = ['fcv import of %s (%s, %d contact rows): numbers kept bit for bit, normals as given (not '
                    'normalised)' % (source, kind, total), how]
        rows = [rows[i][1] for i in chosen]
    else:
        if count is None:
            raise Failure(file, 0, 'a mesh needs --count N (the number of contacts to sample)')
        if mu is None:
            raise Failure(file, 0, 'dim 3 needs --mu X (the friction coefficient, >= 0; --mu 0 for frictionless)')
        verts, faces, label = read_off(file) if kind == 'OFF' else read_obj(file)
        pieces, areas, info = prepare_mesh(file, verts, faces, label)
        dim = 3
        rows = sample_mesh(pieces, areas, verts, count, seed)
        notes = ['%d vertices, %d faces' % (info['vertices'], info['faces'])]
        if info['welded']:
            notes.append('%d duplicate vertices merged' % info['welded'])
        if info['fanned']:
            notes.append('%d non-planar faces fanned into triangles' % info['fanned'])
        if info['flipped']:
            notes.append('faces reversed (the file lists them clockwise seen from outside)')
        comments = ['fcv import of %s (%s mesh: %s)' % (source, kind, '; '.join(notes)),
                    'Sampling: the 3D corpus sampler (scripts/surface_sampler.py) on %d planar pieces: piece by area, '
                    'point uniform on it by rejection from its bounding rectangle in the piece frame; mpmath %d bits, '
                    'rounded to nearest' % (info['pieces'], PREC),
                    'Seed: SplitMix64(%d), uniform (next() >> 11) * 2^-53; contacts in sampling order' % seed]
    if dim == 3 and mu is None:
        raise Failure(file, 0, 'dim 3 needs --mu X (the friction coefficient, >= 0; --mu 0 for frictionless)')
    if dim == 2:
        if mu is None:
            mu = 0.0
        elif mu != 0:
            raise Failure(file, 0, 'dim 2 takes no friction: --mu must be 0 (fcv\'s planar methods are frictionless)')
    for r in rows:
        if not all(math.isfinite(v) for v in r):
            raise Failure(file, 0, 'a sampled coordinate is beyond the double range')
    comments.append('%d contacts: %s' % (len(rows), 'px py nx ny' if dim == 2 else 'px py pz nx ny nz') +
                    (' (inward unit normals, rounded)' if kind in ('OFF', 'OBJ') else ''))
    write_atomic(out, render(comments, obj, dim, mu, rows))


def main(argv):
    if any(a in ('-h', '--help') for a in argv[1:]):
        sys.stdout.write(USAGE + '\n')
        return 0
    try:
        run(argv[1:])
    except Failure as e:
        if e.file is None:
            sys.stderr.write('fcv: import: %s\n' % e.message)
        else:
            sys.stderr.write('fcv: %s:%d: %s\n' % (e.file, e.line, e.message))
        return 2
    except MemoryError:
        sys.stderr.write('fcv: out of memory\n')
        return 2
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
