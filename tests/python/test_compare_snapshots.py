"""scripts/compare_snapshots.py, the byte-for-byte check of two builds' outputs: it applies only its listed
deliberate changes, and it does see a changed number."""
import subprocess
import sys

from conftest import ROOT

SCRIPT = ROOT / 'scripts' / 'compare_snapshots.py'


def compare(tmp_path, old, new, *flags):
    a, b = tmp_path / 'a', tmp_path / 'b'
    a.mkdir(exist_ok=True)
    b.mkdir(exist_ok=True)
    (a / 'c.json').write_text(old)
    (b / 'c.json').write_text(new)
    return subprocess.run([sys.executable, str(SCRIPT), str(a), str(b), *flags], capture_output=True, text=True)


def test_equal_documents_pass(tmp_path):
    doc = '{"oracle":"exact","methods":[{"fault_ratio":0.03380888445,"seconds":1.5}]}'
    assert compare(tmp_path, doc, doc.replace('1.5', 'null')).returncode == 0


def test_ten_digit_numbers_against_round_trip_ones(tmp_path):
    old = '{"mu":0.1763269807,"r":[0.03380888445]}'
    new = '{"mu":0.17632698070846498,"r":[0.033808884452218]}'
    assert compare(tmp_path, old, new).returncode == 1  # bytes differ
    assert compare(tmp_path, old, new, '--digits10').returncode == 0
    assert compare(tmp_path, old, new.replace('0.0338088844', '0.0338088845'), '--digits10').returncode == 1
    assert compare(tmp_path, old, '{"r":[0.033808884452218],"mu":0.17632698070846498}', '--digits10').returncode == 1


def test_only_the_listed_substitutions(tmp_path):
    assert compare(tmp_path, '{"s":"DESIGN.md §6"}', '{"s":"docs/background.md"}').returncode == 0
    assert compare(tmp_path, '{"s":"DESIGN.md §6"}', '{"s":"docs/faults.md"}').returncode == 1
