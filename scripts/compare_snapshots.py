"""Compares two output snapshots (scripts/snapshot_outputs.sh) file by file, byte for byte, after applying to the
OLD one the deliberate changes listed below (each a documented change of the output, not of a result):

  * citations of DESIGN.md (outside the repository) now point into docs/;
  * the snapshots' own directories (where the helper contact sets they compare lie) are the same name;
  * a file moved: float/nsc_filter_algorithm.hpp is algo/nsc_filter_algorithm.hpp;
  * the report's Table 1 prose no longer says "2 threads" (the thread count is --threads now; outputs are the same
    for any count);
  * JSON timing fields are absent from old compare/fuzz JSON (stripped by scripts/strip_timing.py) and null or
    absent in new --no-timing JSON (stripped the same way); the seconds column of the stdout tables is masked;
  * JSON doubles were written with 10 significant digits and are now the shortest decimal that round-trips: with
    --digits10, a JSON file is equal when both parse to the same document (same keys in the same order) whose
    numbers agree once the new ones are rounded to 10 significant digits.

Usage: compare_snapshots.py OLD NEW [--digits10]  — exit 0 when every file is equal, 1 otherwise (the differing files listed)."""
import json
import pathlib
import re
import sys

SUBST = [
    ('DESIGN.md §1', 'docs/architecture.md'), ('DESIGN.md §2', 'docs/numbers.md'), ('DESIGN.md §3', 'docs/faults.md'),
    ('DESIGN.md §4', 'docs/formats.md'), ('DESIGN.md §5', 'docs/cli.md'), ('DESIGN.md §6', 'docs/background.md'),
    ('DESIGN.md §7', 'docs/corpus.md'),
    ('the second reference of §3', 'the second reference (docs/faults.md)'),
    ('float/nsc_filter_algorithm.hpp', 'algo/nsc_filter_algorithm.hpp'),
    ('Both on 2 threads.', 'Both on the same threads (`--threads`, default every core).'),
]
SECONDS = re.compile(r'(,"[a-z_]*seconds":(-?[0-9.eE+-]+|null))|("[a-z_]*seconds":(-?[0-9.eE+-]+|null),)')
TABLE_TIME = re.compile(r' +[0-9]+\.[0-9]{3} +')


def normal(path, text, old, root=None):
    if root:  # inputs written into the snapshot itself are named by its directory
        text = text.replace(str(root), 'SNAPSHOT')
    if old:
        for a, b in SUBST:
            text = text.replace(a, b)
    if path.suffix == '.json':
        text = SECONDS.sub('', text)
    if path.suffix == '.txt' and path.name.startswith(('c2-', 'c3-', 'fuzz')):
        text = TABLE_TIME.sub(' T ', text)  # the tables on stdout carry each run's seconds (%9.3f)
    return text


def same_at_10_digits(a, b):
    if isinstance(a, float) or isinstance(b, float):
        return isinstance(a, (int, float)) and isinstance(b, (int, float)) and float('%.10g' % b) == float(a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(same_at_10_digits(x, y) for x, y in zip(a, b))
    return a == b and type(a) == type(b)


def pairs(text):
    def walk(x):
        if isinstance(x, list) and x and all(isinstance(p, tuple) for p in x):
            return [(k, walk(v)) for k, v in x]
        if isinstance(x, list):
            return [walk(v) for v in x]
        return x
    return json.loads(text, object_pairs_hook=lambda ps: [('{', 0)] + [(k, v) for k, v in ps])


def json_equal(a, b):
    def eq(x, y):
        if isinstance(x, tuple) and isinstance(y, tuple):
            return x[0] == y[0] and eq(x[1], y[1])
        if isinstance(x, list) and isinstance(y, list):
            return len(x) == len(y) and all(eq(p, q) for p, q in zip(x, y))
        return same_at_10_digits(x, y)
    return eq(pairs(a), pairs(b))


DIGITS10 = '--digits10' in sys.argv


def main(old, new):
    old, new = pathlib.Path(old), pathlib.Path(new)
    names = sorted({p.relative_to(old) for p in old.rglob('*') if p.is_file()} |
                   {p.relative_to(new) for p in new.rglob('*') if p.is_file()})
    bad = []
    for n in names:
        a, b = old / n, new / n
        if not a.exists() or not b.exists():
            bad.append('%s: only in %s' % (n, old if a.exists() else new))
            continue
        ta = normal(n, a.read_text(errors='replace'), True, old.resolve())
        tb = normal(n, b.read_text(errors='replace'), False, new.resolve())
        if ta == tb:
            continue
        if DIGITS10 and n.suffix == '.json':
            try:
                if json_equal(ta, tb):
                    continue
            except ValueError:
                pass
        bad.append('%s: differs' % n)
    for b in bad:
        print(b)
    print('%d files compared, %d differ' % (len(names), len(bad)))
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main(*sys.argv[1:3]))
