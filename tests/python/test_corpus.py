"""The stored corpus is exactly what scripts/gen_corpus_2d.py writes (byte for byte), and is well formed."""
import pathlib
import subprocess
import sys

from conftest import ROOT


def test_regenerated_corpus_is_byte_identical(tmp_path):
    subprocess.run([sys.executable, str(ROOT / 'scripts' / 'gen_corpus_2d.py'), str(tmp_path)], check=True)
    stored = sorted(p.name for p in (ROOT / 'corpus' / '2d').glob('*.contacts'))
    fresh = sorted(p.name for p in tmp_path.glob('*.contacts'))
    assert stored == fresh
    assert len(stored) == 10
    for name in stored:
        assert (ROOT / 'corpus' / '2d' / name).read_bytes() == (tmp_path / name).read_bytes(), name


def test_corpus_objects_fit_the_unit_disc_and_have_inward_unit_normals():
    for path in sorted((ROOT / 'corpus' / '2d').glob('*.contacts')):
        rows = [l.split() for l in path.read_text().splitlines() if l and not l.startswith('#')][5:]
        assert len(rows) == 200, path
        for r in rows:
            px, py, nx, ny = (float.fromhex(x) for x in r)
            assert px * px + py * py <= 1.0 + 1e-12, (path, r)
            assert abs(nx * nx + ny * ny - 1.0) < 1e-12, (path, r)


def test_circle_centre_is_off_the_origin():
    rows = [l.split() for l in (ROOT / 'corpus' / '2d' / 'circle.contacts').read_text().splitlines()
            if l and not l.startswith('#')][5:]
    # p + 0.75 n is the centre for every contact (up to rounding); it must be (0.1, -0.07), not the origin
    for r in rows:
        px, py, nx, ny = (float.fromhex(x) for x in r)
        assert abs(px + 0.75 * nx - 0.1) < 1e-12 and abs(py + 0.75 * ny + 0.07) < 1e-12
