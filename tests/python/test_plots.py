"""scripts/fcv_plots.py draws the report's pictures and a self-contained report.html from a plots JSON: every
picture is a valid PNG of a sensible size, two runs give the same bytes, a bad file is one `fcv: FILE:0:` line and
exit 2, and report.html opens in headless Chromium without an error (docs/cli.md §Pictures)."""
import importlib.util
import json
import math
import os
import re
import struct
import subprocess
import sys
import warnings

import pytest

with warnings.catch_warnings():                      # matplotlib's own deprecation warnings on import
    warnings.simplefilter('ignore')
    import matplotlib.image

from conftest import ROOT, run

SCRIPT = ROOT / 'scripts' / 'fcv_plots.py'
PYTHON = sys.executable
CHROMIUM = os.environ.get('FCV_CHROMIUM', '/usr/bin/chromium-headless-shell')
PNG_SIGNATURE = b'\x89PNG\r\n\x1a\n'

_spec = importlib.util.spec_from_file_location('fcv_plots', SCRIPT)
fp = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(fp)


# ---------------------------------------------------------------- the synthetic plots JSON

def synthetic():
    n = 8
    pts = [[math.cos(2 * math.pi * i / n), 0.6 * math.sin(2 * math.pi * i / n)] for i in range(n)]
    nrm = [[-x, -y / 0.36] for x, y in pts]
    pts3, nrm3 = [], []
    for i in range(30):                                   # a Fibonacci sphere
        z = -1 + 2 * (i + 0.5) / 30
        r, t = math.sqrt(1 - z * z), i * 2.39996
        pts3.append([r * math.cos(t), r * math.sin(t), z])
        nrm3.append([-r * math.cos(t), -r * math.sin(t), -z])
    sweep_points = [('double', 53, 120, 100, 20), ('long double', 64, 21, 1, 20), ('float128', 113, 20, 0, 20),
                    ('mpfr-128', 128, 20, 0, 20)]
    return {
        'title': 'fcv report <script>alert("t")</script> & co',
        'objects': [
            {'object': 'hexagon', 'file': 'corpus/2d/hexagon.contacts', 'dim': 2, 'mu': 0, 'points': pts,
             'normals': nrm, 'queries': 70,
             'methods': [
                 {'name': 'naive', 'false_positive': 12, 'false_negative': 3, 'boundary_faults': 0,
                  'fp_per_contact': [0, 5, 7, 0, 12, 3, 1, 0], 'fn_per_contact': [1, 0, 0, 2, 0, 0, 3, 0],
                  'examples': [
                      {'quad': [0, 1, 2, 3], 'oracle': 'fc', 'said': 'not-fc', 'reproducer': 'repro/hex 0.contacts'},
                      {'quad': [1, 2, 4, 5], 'oracle': 'not-fc', 'said': 'fc', 'reproducer': ''},
                      {'quad': [1, 2, 4, 6], 'oracle': 'not-fc', 'said': '<fc>',
                       'reproducer': 'javascript:alert(1)'}]},
                 {'name': 'nsc_filter', 'false_positive': 0, 'false_negative': 0,
                  'fp_per_contact': [0] * n, 'fn_per_contact': [0] * n}]},
            {'object': 'Sphere', 'file': 'corpus/3d/sphere.contacts', 'dim': 3, 'mu': '0x1p-1', 'points': pts3,
             'normals': nrm3, 'queries': 27405,
             'methods': [
                 {'name': 'linearized_8', 'false_positive': 0, 'false_negative': 240,
                  'fp_per_contact': [0] * 30, 'fn_per_contact': [(i * 37) % 150 for i in range(30)],
                  'examples': [{'quad': [0, 4, 9, 17], 'oracle': 'fc', 'said': 'not-fc',
                                'reproducer': 'r/sphere-0.contacts'}]}]}],
        'fuzz': [
            {'class': 'nudged-exact', 'queries': 20000, 'methods': [
                {'name': 'naive', 'false_positive': 1, 'false_negative': 2, 'failed': 0},
                {'name': 'nsc_filter', 'false_positive': 0, 'false_negative': 0, 'failed': 0}]},
            {'class': 'near degenerate', 'queries': 5000, 'methods': [
                {'name': 'naive', 'false_positive': 0, 'false_negative': 0, 'failed': 0},
                {'name': 'nsc_filter', 'false_positive': 0, 'false_negative': 17, 'failed': 1}]}],
        'sweep': [
            {'method': 'naive', 'what': 'planar naive test on the corpus sample', 'points': [
                {'precision': p, 'bits': b, 'queries': 90000, 'faults': f, 'rounding': r, 'algorithmic': a}
                for p, b, f, r, a in sweep_points]},
            {'method': 'hull', 'what': '', 'points': [
                {'precision': 'double', 'bits': 53, 'queries': 1000, 'faults': 3, 'rounding': 3, 'algorithmic': 0},
                {'precision': 'mpfr-128', 'bits': 128, 'queries': 1000, 'faults': 0, 'rounding': 0,
                 'algorithmic': 0}]}],
        'tables': [{'title': 'Faults per object', 'header': ['object', 'method', 'FP', 'FN'],
                    'rows': [['hexagon', 'naive', '12', '3'], ['Sphere', 'linearized_8', '0', '240'],
                             ['<i>x</i>', 'y & z', '0', '0']]}],
    }


EXPECTED = ['failure-map-hexagon-naive.png', 'failure-map-sphere-linearized-8.png', 'fuzz-classes.png',
            'precision-sweep.png', 'report.html']


def plots(tmp_path, doc, name='plots.json', out='out'):
    src = tmp_path / name
    src.write_text(json.dumps(doc, indent=1))
    r = run(PYTHON, SCRIPT, src, '--out', tmp_path / out)
    return r, tmp_path / out


@pytest.fixture(scope='module')
def drawn(tmp_path_factory):
    tmp = tmp_path_factory.mktemp('plots')
    r, out = plots(tmp, synthetic())
    assert r.returncode == 0, r.stderr
    assert r.stderr == ''
    return out


def png_size(data):
    """(width, height) from the PNG signature and the IHDR chunk, which must come first."""
    assert data[:8] == PNG_SIGNATURE, 'not a PNG signature'
    length, kind = struct.unpack('>I4s', data[8:16])
    assert kind == b'IHDR' and length == 13, 'the first chunk is not IHDR'
    width, height = struct.unpack('>II', data[16:24])
    return width, height


# ---------------------------------------------------------------- the pictures

def test_every_expected_file_and_no_other(drawn):
    assert sorted(p.name for p in drawn.iterdir()) == sorted(EXPECTED)   # no map for a method without faults


@pytest.mark.parametrize('name', [n for n in EXPECTED if n.endswith('.png')])
def test_pictures_are_pngs_of_a_sensible_size(drawn, name):
    data = (drawn / name).read_bytes()
    width, height = png_size(data)
    assert 1000 <= width <= 1600, (name, width)
    assert 300 <= height <= 2400, (name, height)
    img = matplotlib.image.imread(drawn / name)                  # decodes the whole file
    assert img.shape[:2] == (height, width)
    assert img.std() > 0.01, 'a blank picture'


def test_two_runs_give_the_same_bytes(drawn, tmp_path):
    r, again = plots(tmp_path, synthetic())
    assert r.returncode == 0, r.stderr
    for name in EXPECTED:
        assert (again / name).read_bytes() == (drawn / name).read_bytes(), name


def test_only_the_title_gives_a_report_without_pictures(tmp_path):
    r, out = plots(tmp_path, {'title': 'empty', 'objects': [], 'fuzz': None})
    assert r.returncode == 0, r.stderr
    assert [p.name for p in out.iterdir()] == ['report.html']
    assert '<img' not in (out / 'report.html').read_text()


def test_partial_objects_are_drawn(tmp_path):
    # no coordinates, no per-contact counts: still a picture; an object without faults: none
    doc = {'title': 't', 'objects': [{'object': 'bare', 'methods': [{'name': 'm', 'false_positive': 2}]},
                                     {'object': 'clean', 'dim': 3, 'points': [[0, 0, 0]],
                                      'methods': [{'name': 'm'}]}],
           'sweep': [{'method': 'z', 'points': [{'precision': 'double', 'bits': 53, 'queries': 10}]}]}
    r, out = plots(tmp_path, doc)
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in out.iterdir()) == ['failure-map-bare-m.png', 'precision-sweep.png',
                                                      'report.html']
    for name in ('failure-map-bare-m.png', 'precision-sweep.png'):
        png_size((out / name).read_bytes())


def test_names_are_filesystem_safe_and_unique():
    assert fp.slug('Long double_X/..') == 'long-double-x---'
    assert fp.slug('nsc-filter 2') == 'nsc-filter-2'
    assert re.fullmatch(r'[a-z0-9-]*', fp.slug('Ä ü:*?"<>|\\\t'))
    names = fp.Names()
    assert [names.take(k) for k in ('a-b', 'a-b', 'a-b', 'a-b-2')] == ['a-b', 'a-b-2', 'a-b-3', 'a-b-2-2']


# ---------------------------------------------------------------- bad input

BAD = {
    'not-json.json': '{"title": ',
    'a-list.json': '[1, 2]',
    'no-title.json': '{"objects": []}',
    'title-number.json': '{"title": 3}',
    'nan.json': '{"title": "t", "sweep": NaN}',
    'wrong-type.json': '{"title": "t", "fuzz": [{"class": "c", "queries": "many"}]}',
    'negative.json': '{"title": "t", "fuzz": [{"class": "c", "queries": -1}]}',
    'short-counts.json': '{"title": "t", "objects": [{"dim": 2, "points": [[0, 0], [1, 0]], '
                         '"methods": [{"name": "m", "fp_per_contact": [1]}]}]}',
    'bad-dim.json': '{"title": "t", "objects": [{"dim": 4}]}',
    'bad-point.json': '{"title": "t", "objects": [{"dim": 3, "points": [[0, 0]]}]}',
    'empty.json': '',
}


@pytest.mark.parametrize('name', sorted(BAD))
def test_malformed_json_is_one_line_and_exit_2(tmp_path, name):
    src = tmp_path / name
    src.write_text(BAD[name])
    r = run(PYTHON, SCRIPT, src, '--out', tmp_path / 'out')
    assert r.returncode == 2
    lines = r.stderr.splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith('fcv: %s:0: ' % src) and len(lines[0]) > len('fcv: %s:0: ' % src), lines[0]
    assert r.stdout == ''
    assert not (tmp_path / 'out' / 'report.html').exists()


def test_missing_json_is_one_line_and_exit_2(tmp_path):
    src = tmp_path / 'absent.json'
    r = run(PYTHON, SCRIPT, src, '--out', tmp_path / 'out')
    assert r.returncode == 2
    assert r.stderr == 'fcv: %s:0: no such file\n' % src


def test_usage_error_exits_2(tmp_path):
    r = run(PYTHON, SCRIPT)
    assert r.returncode == 2 and r.stderr.startswith('fcv: ') and len(r.stderr.splitlines()) == 1


# ---------------------------------------------------------------- report.html, read as text

def test_report_is_escaped_linked_and_self_contained(drawn):
    text = (drawn / 'report.html').read_text()
    assert '<script>alert' not in text and '&lt;script&gt;alert(&quot;t&quot;)' in text
    assert '<i>x</i>' not in text and '&lt;i&gt;x&lt;/i&gt;' in text and 'y &amp; z' in text
    assert '<fc>' not in text and '&lt;fc&gt;' in text
    ids = set(re.findall(r'\bid="([^"]+)"', text))
    for k in (1, 2, 3):
        assert 'fault-hexagon-naive-%d' % k in ids
    assert 'fault-sphere-linearized-8-1' in ids and 'fault-sphere-linearized-8-2' not in ids
    anchors = re.findall(r'href="#([^"]+)"', text)
    assert set(anchors) <= ids, set(anchors) - ids
    # each failure map's caption links to its examples
    for key, count in (('hexagon-naive', 3), ('sphere-linearized-8', 1)):
        fig = re.search(r'<figure id="failure-map-%s">.*?</figure>' % key, text, re.S).group(0)
        assert re.findall(r'href="#(fault-%s-\d+)"' % key, fig) == ['fault-%s-%d' % (key, k)
                                                                      for k in range(1, count + 1)]
    # reproducers: a relative link when given; a scheme is not linked
    assert 'href="repro/hex%200.contacts"' in text and 'href="r/sphere-0.contacts"' in text
    assert 'href="javascript:' not in text and 'javascript:alert(1)' in text
    # no external resources
    srcs = re.findall(r'\bsrc="([^"]*)"', text)
    assert len(srcs) == 4 and all(s.startswith('data:image/png;base64,') for s in srcs)
    assert not re.search(r'\b(src|href)="(https?:)?//', text)
    assert '<link' not in text and '@import' not in text and 'url(' not in text


# ---------------------------------------------------------------- report.html, opened in headless Chromium

def chromium_dom(path, tmp_path):
    if not (os.path.isfile(CHROMIUM) and os.access(CHROMIUM, os.X_OK)):
        pytest.fail('headless Chromium not found at %s: scripts/install-deps.sh installs it (Debian package '
                    'chromium-headless-shell); set FCV_CHROMIUM to use another binary' % CHROMIUM)
    cmd = [CHROMIUM, '--no-sandbox', '--disable-gpu', '--headless', '--no-first-run', '--disable-extensions',
           '--user-data-dir=%s' % (tmp_path / 'chromium-profile'), '--virtual-time-budget=2000',
           '--dump-dom', path.resolve().as_uri()]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=180)
    assert r.returncode == 0, 'chromium failed (%d): %s' % (r.returncode, r.stderr[-2000:])
    m = re.search(r'<body[^>]*>', r.stdout)
    assert m, 'no <body> in the DOM chromium dumped: %s' % r.stdout[:500]
    return r.stdout, m.group(0)


def test_report_opens_in_chromium_without_errors(drawn, tmp_path):
    dom, body = chromium_dom(drawn / 'report.html', tmp_path)
    assert 'data-fcv-error' not in dom, body
    assert 'data-fcv-ok="1"' in body, body
    imgs = re.findall(r'<img\b[^>]*>', dom)
    assert len(imgs) == 4
    for img in imgs:
        src = re.search(r'\bsrc="([^"]*)"', img).group(1)
        assert src.startswith('data:image/png;base64,'), src[:80]


def test_the_browser_check_sees_errors(drawn, tmp_path):
    # the same page with a script error, and with a picture that does not decode: the flags say so
    text = (drawn / 'report.html').read_text()
    broken = tmp_path / 'script-error.html'
    broken.write_text(text.replace('</body>', '<script>undefinedFunction();</script></body>'))
    dom, body = chromium_dom(broken, tmp_path)
    assert 'data-fcv-error' in body and 'data-fcv-ok' not in body, body
    bad_img = tmp_path / 'bad-picture.html'
    bad_img.write_text(re.sub(r'base64,[A-Za-z0-9+/=]{100}', 'base64,AAAA', text, count=1))
    dom, body = chromium_dom(bad_img, tmp_path)
    assert 'data-fcv-error' in body and 'did not decode' in body and 'data-fcv-ok' not in body, body
