#!/usr/bin/env python3
"""Seed corpora for the libFuzzer targets, written as OUT/<target>_seed_corpus.zip (OSS-Fuzz's convention):
fuzz_contacts_parser gets the stored corpus and regression files; fuzz_planar_batch gets 8 random inputs per
whole-set class; fuzz_planar_differential gets, for every
degeneracy class, byte strings whose first word selects that class; fuzz_spatial_differential gets the same for the
spatial classes, and quadruples of every corpus/3d object written as words that the decoders turn back into those
contacts (fuzz/generators3d.hpp describes the layout) plus spheres like the corpus sphere (fixed random.Random
seeds, so the zips are the same on every machine)."""
import math
import pathlib
import random
import struct
import sys
import zipfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
CLASSES = 12  # fuzz/generators.cpp: generator_classes()
SPATIAL_CLASSES = 7  # fuzz/generators3d.cpp: spatial_generator_classes()
WHOLE_CLASSES = 5  # fuzz/generators.cpp: whole_set_classes()
CONCURRENT, MIRRORED = 1, 3  # their indices
TAN10 = float.fromhex('0x1.691e1ebc5cbbcp-3')
MU_WORD = {0.0: 0, TAN10: 1, 0.5: 2, 1.0: 3, 0.75: 4, 1e6: 5}  # pick_mu: below(8)


def word(w):
    """One word of fuzz::ByteWords: 8 bytes, big-endian."""
    return (w % 2**64).to_bytes(8, 'big')


def raw(x):
    """A double as the word fuzz::word_coordinate reads back as itself (0 or magnitude in [2^-64, 2^64])."""
    assert x == 0 or 2.0**-64 <= abs(x) <= 2.0**64, x
    return struct.pack('>d', x)


def number(tok):
    return float.fromhex(tok) if 'x' in tok.lower() else float(tok)


def read_3d(path):
    mu, rows = None, []
    for line in path.read_text().splitlines():
        t = line.split('#', 1)[0].split()
        if not t or t[0] in ('fcv-contacts', 'object', 'dim', 'count'):
            continue
        if t[0] == 'mu':
            mu = number(t[1])
        else:
            rows.append([number(x) for x in t])
    return mu, rows


def quad_seed(mu, contacts, rng, heavy):
    """mirrored-repeated with the four contacts as its base and one or two copies; the quadruple pick (word 0) is
    then exactly these four contacts; the word after it selects the target's heavy checks (1 mod 8) or not."""
    copies = rng.randrange(1, 3)
    b = word(MIRRORED) + word(MU_WORD[mu]) + word(2) + word(copies - 1)  # base = 2 + 2, copies = 1 + (copies - 1)
    for c in contacts:
        b += b''.join(raw(x) for x in c)
    for k in range(copies):
        b += word(rng.randrange(4)) + word(rng.randrange(4 + k))  # repeat or mirror (kind), of which contact
    return b + word(0) + word(1 if heavy else 0)


def sphere_seed(rng, heavy):
    """concurrent, nearly mode, centred like corpus/3d/sphere.contacts: centre (1/10, -7/100, 1/20), radius 1/2."""
    n = rng.randrange(3)  # 4 + n contacts
    b = word(CONCURRENT) + word(1) + word(n) + word(0) + word(rng.randrange(5))
    b += raw(0.1) + raw(-0.07) + raw(0.05) + raw(0.5) + word(rng.randrange(2))  # n = c - p (1) or -u (0)
    for _ in range(4 + n):
        b += word(rng.randrange(3)) + word(rng.randrange(6)) + word(rng.randrange(8))
    return b + word(rng.randrange(math.comb(4 + n, 4))) + word(1 if heavy else 0)


def put(z, name, data):
    """A zip member with a fixed time stamp: the same bytes on every run."""
    z.writestr(zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0)), data)


def main(out):
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out / 'fuzz_contacts_parser_seed_corpus.zip', 'w') as z:
        for p in sorted((ROOT / 'corpus').rglob('*.contacts')):  # names unique: 2d/circle, 2d-exact/unit/circle, …
            put(z, p.relative_to(ROOT / 'corpus').as_posix().replace('/', '_'), p.read_bytes())
    with zipfile.ZipFile(out / 'fuzz_planar_differential_seed_corpus.zip', 'w') as z:
        rng = random.Random(20261213)
        for c in range(CLASSES):
            for k in range(8):
                body = bytes(rng.randrange(256) for _ in range(248))
                put(z, 'class%d-%d' % (c, k), c.to_bytes(8, 'big') + body)
    with zipfile.ZipFile(out / 'fuzz_planar_batch_seed_corpus.zip', 'w') as z:
        rng = random.Random(20261216)
        for c in range(WHOLE_CLASSES):
            for k in range(8):
                body = bytes(rng.randrange(256) for _ in range(2048))
                put(z, 'whole%d-%d' % (c, k), word(c) + body)
    with zipfile.ZipFile(out / 'fuzz_spatial_differential_seed_corpus.zip', 'w') as z:
        rng = random.Random(20261219)
        for c in range(SPATIAL_CLASSES):
            for k in range(8):
                body = bytes(rng.randrange(256) for _ in range(320))
                put(z, 'class%d-%d' % (c, k), word(c) + body)
        for p in sorted((ROOT / 'corpus' / '3d').glob('*.contacts')):
            mu, rows = read_3d(p)
            for k in range(8):
                q = sorted(rng.sample(range(len(rows)), 4))
                m = mu if k < 6 else (0.0, 1.0)[k - 6]  # the object's mu, then frictionless and mu = 1
                put(z, '%s-%d-%d-%d-%d-%d' % (p.stem, k, *q), quad_seed(m, [rows[i] for i in q], rng, k % 2 == 0))
        for k in range(8):
            put(z, 'sphere-like-%d' % k, sphere_seed(rng, k % 2 == 0))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1]))
