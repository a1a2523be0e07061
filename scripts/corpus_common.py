"""Number formatting shared by fcv's corpus generators (gen_corpus_2d.py, gen_corpus_3d.py).

dbl rounds an mpmath number once, to nearest (ties to even), to a double; hexa writes a double exactly as glibc's
C99 %a prints it, so a generated file has the bytes model/contacts_io.cpp's writer (format_contacts) would produce.
The caller sets mpmath's working precision (both generators use 256 bits) before calling dbl.
"""
from mpmath import mpf
from mpmath.libmp.libmpf import to_float


def dbl(x):
    """x rounded to the nearest double (ties to even)."""
    return to_float(mpf(x)._mpf_, rnd='n')


def hexa(x):
    """C99 %a as glibc prints it: 0x1.8p-1, 0x1p+0, 0x0p+0, -0x0p+0."""
    if x == 0.0:
        return '-0x0p+0' if str(x).startswith('-') else '0x0p+0'
    h = float.hex(x)  # e.g. '0x1.8000000000000p-1'
    sign = ''
    if h.startswith('-'):
        sign, h = '-', h[1:]
    mant, exp = h[2:].split('p')
    if '.' in mant:
        head, frac = mant.split('.')
        frac = frac.rstrip('0')
        mant = head + ('.' + frac if frac else '')
    e = int(exp)
    return '%s0x%sp%s%d' % (sign, mant, '+' if e >= 0 else '-', abs(e))
