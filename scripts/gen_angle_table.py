#!/usr/bin/env python3
"""Writes algo/angle.cpp: the octant constants of fcv's own atan2 (algo/angle.hpp), from mpmath at 200 bits.

For c = k/32, k = 0 … 32, the constants atan c, π/2 − atan c, π − atan c and π/2 + atan c, each as a pair
hi + lo of doubles: hi rounded to nearest, lo the remainder rounded to nearest. Deterministic: the same bytes on
every run (a pytest regenerates the file and compares).
usage: gen_angle_table.py [OUT]   (default: algo/angle.cpp beside this script's repository)
"""
import os
import sys

import mpmath


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), '..', 'algo', 'angle.cpp')
    mpmath.mp.prec = 200
    half_pi, pi = mpmath.pi / 2, mpmath.pi
    rows = [[], [], [], []]
    for k in range(33):
        a = mpmath.atan(mpmath.mpf(k) / 32)
        for r, v in enumerate((a, half_pi - a, pi - a, half_pi + a)):
            hi = float(v)  # mpmath rounds to nearest
            lo = float(v - mpmath.mpf(hi))
            rows[r].append((hi, lo))

    def table(part):
        lines = []
        for r in range(4):
            vals = [(h if part == 0 else l).hex() for h, l in rows[r]]
            chunks = [', '.join(vals[i:i + 4]) for i in range(0, 33, 4)]
            lines.append('     {' + ',\n      '.join(chunks) + '}')
        return ',\n'.join(lines)

    text = ('// algo/angle.cpp — written by scripts/gen_angle_table.py; do not edit. The octant constants of fcv\'s own\n'
            '// atan2 (algo/angle.hpp): for c = k/32, rows atan c, π/2 − atan c, π − atan c, π/2 + atan c, as hi + lo.\n'
            '#include "algo/angle.hpp"\n\n'
            'namespace fcv::flt::angle_detail {\n\n'
            'const OctantTable kOctants = {\n'
            '    {\n' + table(0) + '},\n'
            '    {\n' + table(1) + '}};\n\n'
            '}  // namespace fcv::flt::angle_detail\n')
    with open(out, 'w') as f:
        f.write(text)


if __name__ == '__main__':
    main()
