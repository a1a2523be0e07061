"""algo/angle.cpp is exactly what scripts/gen_angle_table.py writes (byte for byte)."""
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_regenerated_angle_table_is_byte_identical(tmp_path):
    out = tmp_path / 'angle.cpp'
    subprocess.run([sys.executable, str(ROOT / 'scripts' / 'gen_angle_table.py'), str(out)], check=True)
    assert out.read_bytes() == (ROOT / 'algo' / 'angle.cpp').read_bytes()
