#!/usr/bin/env python3
"""Seed corpora for the libFuzzer targets, written as OUT/<target>_seed_corpus.zip (OSS-Fuzz's convention):
fuzz_contacts_parser gets the stored corpus and regression files; fuzz_planar_differential gets, for every
degeneracy class, byte strings whose first word selects that class (fixed random.Random seeds, so the zips are the
same on every machine)."""
import pathlib
import random
import sys
import zipfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
CLASSES = 7  # fuzz/generators.cpp: generator_classes()


def main(out):
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out / 'fuzz_contacts_parser_seed_corpus.zip', 'w') as z:
        for p in sorted((ROOT / 'corpus').rglob('*.contacts')):
            z.writestr(p.name, p.read_bytes())
    with zipfile.ZipFile(out / 'fuzz_planar_differential_seed_corpus.zip', 'w') as z:
        rng = random.Random(20261213)
        for c in range(CLASSES):
            for k in range(8):
                body = bytes(rng.randrange(256) for _ in range(248))
                z.writestr('class%d-%d' % (c, k), c.to_bytes(8, 'big') + body)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1]))
