#!/usr/bin/env python3
"""Draws the pictures of an fcv report from a plots JSON document and writes them, with one self-contained
report.html, into a directory (docs/cli.md §Pictures says what each picture shows and how to read it).

usage: fcv_plots.py PLOTS_JSON --out DIR

Pictures (PNG, matplotlib Agg, fixed size and dpi; the same input gives the same bytes):
  failure-map-OBJECT-METHOD.png  one per object and method with any fault: the contacts drawn on the object (2D:
                                 points, short inward-normal arrows and the outline through the points in file
                                 order; 3D: a scatter), each coloured by how many faulting quadruples it takes
                                 part in, false positives and false negatives in two panels (0 is light grey);
  fuzz-classes.png               fault ratio (FP + FN) / queries per fuzz class and method, grouped horizontal
                                 bars on a log axis, a ratio of 0 drawn as a "0" marker at the axis' left end;
  precision-sweep.png            per swept method, the fault ratio (all, rounding, algorithmic) against the mantissa
                                 bits of the precision, one panel per method, log axis with 0 drawn as above;
  report.html                    the title, the tables, every picture with its caption and the fault examples
                                 (anchors fault-OBJECT-METHOD-K, K from 1), everything inline (PNG as data: URIs).
A picture without data (no fuzz classes, no sweep, no object with a fault) is not written.

File names and anchors: every name is lower-cased and each character outside [a-z0-9-] becomes '-' ("nsc_filter"
-> "nsc-filter", "long double" -> "long-double"); when two objects/methods give the same name, the later ones get
"-2", "-3", ... in input order.

The input (written by the C++ side, `fcv report` and `fcv gate --plots DIR`): an object with "title" (a string,
required) and optional "objects", "fuzz", "sweep", "tables" (schema in docs/cli.md §Pictures); absent, null or
empty members mean no data.  A value of the wrong type, a negative count or a per-contact list whose length is not
the number of points makes the file malformed.

Exit status 0 on success; 2 on a missing, unreadable or malformed JSON file (one line `fcv: FILE:0: what is wrong`
on stderr) or a directory that cannot be written (`fcv: DIR:0: cannot write file`), and on a usage error.
"""
import argparse
import base64
import html
import json
import math
import pathlib
import re
import sys
import urllib.parse

import matplotlib

matplotlib.rcdefaults()                      # no user matplotlibrc: the same pictures on every machine
matplotlib.use('Agg', force=True)
import matplotlib.pyplot as plt              # noqa: E402
import matplotlib.colors as mcolors         # noqa: E402
import matplotlib.ticker as mticker         # noqa: E402
from matplotlib.lines import Line2D          # noqa: E402
from matplotlib.patches import Patch         # noqa: E402
import numpy as np                           # noqa: E402

DPI = 100
PNG_METADATA = {'Software': None}            # no matplotlib version in the file: bytes depend on the input only
ZERO_GREY = '#d4d4d4'
METHOD_COLOURS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b', '#e377c2',
                  '#7f7f7f', '#bcbd22']

plt.rcParams.update({
    'svg.hashsalt': 'fcv',                   # fixed ids should an SVG ever be written
    'font.family': 'DejaVu Sans',            # shipped with matplotlib
    'font.size': 12,
    'axes.titlesize': 13,
    'axes.labelsize': 12,
    'xtick.labelsize': 11,
    'ytick.labelsize': 11,
    'legend.fontsize': 11,
    'figure.titlesize': 15,
    'figure.dpi': DPI,
    'savefig.dpi': DPI,
    'image.cmap': 'viridis',
    'axes.grid': False,
    'path.simplify': True,
})


class InputError(Exception):
    """The plots JSON is malformed: the message says where and what."""


# ---------------------------------------------------------------------------------------------------- names

def slug(name):
    """Lower-case; every character outside [a-z0-9-] becomes '-'."""
    return ''.join(c if ('a' <= c <= 'z' or '0' <= c <= '9' or c == '-') else '-' for c in str(name).lower())


class Names:
    """Unique file-name / anchor keys, given in input order: a repeated key gets -2, -3, ..."""

    def __init__(self):
        self.used = set()

    def take(self, key):
        k, i = key, 2
        while k in self.used:
            k = '%s-%d' % (key, i)
            i += 1
        self.used.add(k)
        return k


# ---------------------------------------------------------------------------------------------------- input

def _type(v):
    return 'null' if v is None else {bool: 'a boolean', str: 'a string', list: 'a list', dict: 'an object'}.get(
        type(v), 'a number')


def opt_list(d, key, where):
    v = d.get(key)
    if v is None:
        return []
    if not isinstance(v, list):
        raise InputError('%s%s: expected a list, got %s' % (where, key, _type(v)))
    return v


def opt_obj(v, where):
    if not isinstance(v, dict):
        raise InputError('%s: expected an object, got %s' % (where, _type(v)))
    return v


def opt_str(d, key, where, default=''):
    v = d.get(key)
    if v is None:
        return default
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return repr(v) if isinstance(v, float) else str(v)
    if not isinstance(v, str):
        raise InputError('%s%s: expected a string, got %s' % (where, key, _type(v)))
    return v


def as_real(v, where):
    """A finite number; a string is read as a decimal or a hex float ("0x1.8p-1")."""
    if isinstance(v, bool) or v is None:
        raise InputError('%s: expected a number, got %s' % (where, _type(v)))
    if isinstance(v, str):
        try:
            x = float.fromhex(v) if 'x' in v.lower() else float(v)
        except ValueError:
            raise InputError('%s: expected a number, got "%s"' % (where, v))
    elif isinstance(v, (int, float)):
        x = float(v)
    else:
        raise InputError('%s: expected a number, got %s' % (where, _type(v)))
    if not math.isfinite(x):
        raise InputError('%s: not a finite number' % where)
    return x


def as_count(v, where):
    """A whole number >= 0 (a float that is a whole number is accepted)."""
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise InputError('%s: expected a whole number, got %s' % (where, _type(v)))
    if isinstance(v, float):
        if not (math.isfinite(v) and v == int(v)):
            raise InputError('%s: expected a whole number, got %r' % (where, v))
        v = int(v)
    if v < 0:
        raise InputError('%s: negative count %d' % (where, v))
    return v


def opt_count(d, key, where):
    v = d.get(key)
    return 0 if v is None else as_count(v, where + key)


def vectors(d, key, where, dim):
    out = []
    for i, row in enumerate(opt_list(d, key, where)):
        w = '%s%s[%d]' % (where, key, i)
        if not isinstance(row, list) or len(row) < dim:
            raise InputError('%s: expected a list of %d numbers, got %s' % (w, dim, _type(row) if not isinstance(
                row, list) else '%d' % len(row)))
        out.append([as_real(x, '%s[%d]' % (w, j)) for j, x in enumerate(row[:dim])])
    return out


def counts(d, key, where, n):
    v = opt_list(d, key, where)
    out = [as_count(x, '%s%s[%d]' % (where, key, i)) for i, x in enumerate(v)]
    if out and n is not None and len(out) != n:
        raise InputError('%s%s: %d numbers, the object has %d points' % (where, key, len(out), n))
    return out


def read_document(path):
    """The plots JSON, checked and normalised; raises InputError."""
    try:
        text = pathlib.Path(path).read_text(encoding='utf-8')
    except FileNotFoundError:
        raise InputError('no such file')
    except IsADirectoryError:
        raise InputError('is a directory, not a JSON file')
    except UnicodeDecodeError as e:
        raise InputError('not UTF-8 text (%s)' % e.reason)
    except OSError as e:
        raise InputError('cannot read file (%s)' % (e.strerror or e))
    try:
        doc = json.loads(text, parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
    except json.JSONDecodeError as e:
        raise InputError('not JSON: %s at line %d column %d' % (e.msg, e.lineno, e.colno))
    except ValueError as e:
        raise InputError('not JSON: %s is not a JSON number' % e)
    if not isinstance(doc, dict):
        raise InputError('expected a JSON object at the top, got %s' % _type(doc))
    if 'title' not in doc:
        raise InputError('no "title"')
    if not isinstance(doc['title'], str):
        raise InputError('title: expected a string, got %s' % _type(doc['title']))
    out = {'title': doc['title'], 'objects': [], 'fuzz': [], 'sweep': [], 'tables': []}

    for i, o in enumerate(opt_list(doc, 'objects', '')):
        w = 'objects[%d].' % i
        o = opt_obj(o, w[:-1])
        dim = o.get('dim', 2)
        if dim is None:
            dim = 2
        if isinstance(dim, bool) or dim not in (2, 3):
            raise InputError('%sdim: expected 2 or 3, got %s' % (w, json.dumps(dim)))
        pts = vectors(o, 'points', w, dim)
        nrm = vectors(o, 'normals', w, dim)
        if nrm and pts and len(nrm) != len(pts):
            raise InputError('%snormals: %d entries, the object has %d points' % (w, len(nrm), len(pts)))
        n = len(pts) if pts else None
        obj = {'object': opt_str(o, 'object', w), 'file': opt_str(o, 'file', w), 'dim': dim,
               'mu': opt_str(o, 'mu', w), 'points': pts, 'normals': nrm, 'queries': opt_count(o, 'queries', w),
               'methods': []}
        for j, m in enumerate(opt_list(o, 'methods', w)):
            wm = '%smethods[%d].' % (w, j)
            m = opt_obj(m, wm[:-1])
            meth = {'name': opt_str(m, 'name', wm), 'fp': opt_count(m, 'false_positive', wm),
                    'fn': opt_count(m, 'false_negative', wm), 'boundary': opt_count(m, 'boundary_faults', wm),
                    'fp_per_contact': counts(m, 'fp_per_contact', wm, n),
                    'fn_per_contact': counts(m, 'fn_per_contact', wm, n), 'examples': []}
            for k, e in enumerate(opt_list(m, 'examples', wm)):
                we = '%sexamples[%d].' % (wm, k)
                e = opt_obj(e, we[:-1])
                quad = [as_count(q, '%squad[%d]' % (we, t)) for t, q in enumerate(opt_list(e, 'quad', we))]
                meth['examples'].append({'quad': quad, 'oracle': opt_str(e, 'oracle', we),
                                         'said': opt_str(e, 'said', we), 'reproducer': opt_str(e, 'reproducer', we)})
            obj['methods'].append(meth)
        out['objects'].append(obj)

    for i, c in enumerate(opt_list(doc, 'fuzz', '')):
        w = 'fuzz[%d].' % i
        c = opt_obj(c, w[:-1])
        cls = {'class': opt_str(c, 'class', w), 'queries': opt_count(c, 'queries', w), 'methods': []}
        for j, m in enumerate(opt_list(c, 'methods', w)):
            wm = '%smethods[%d].' % (w, j)
            m = opt_obj(m, wm[:-1])
            cls['methods'].append({'name': opt_str(m, 'name', wm), 'fp': opt_count(m, 'false_positive', wm),
                                   'fn': opt_count(m, 'false_negative', wm), 'failed': opt_count(m, 'failed', wm)})
        out['fuzz'].append(cls)

    for i, s in enumerate(opt_list(doc, 'sweep', '')):
        w = 'sweep[%d].' % i
        s = opt_obj(s, w[:-1])
        sw = {'method': opt_str(s, 'method', w), 'what': opt_str(s, 'what', w), 'points': []}
        for j, p in enumerate(opt_list(s, 'points', w)):
            wp = '%spoints[%d].' % (w, j)
            p = opt_obj(p, wp[:-1])
            if p.get('bits') is None:
                raise InputError('%sbits: missing' % wp)
            sw['points'].append({'precision': opt_str(p, 'precision', wp), 'bits': as_count(p['bits'], wp + 'bits'),
                                 'queries': opt_count(p, 'queries', wp), 'faults': opt_count(p, 'faults', wp),
                                 'rounding': opt_count(p, 'rounding', wp),
                                 'algorithmic': opt_count(p, 'algorithmic', wp)})
        sw['points'].sort(key=lambda p: p['bits'])          # stable: equal bits keep their input order
        out['sweep'].append(sw)

    for i, t in enumerate(opt_list(doc, 'tables', '')):
        w = 'tables[%d].' % i
        t = opt_obj(t, w[:-1])
        header = [opt_str({'h': h}, 'h', '%sheader[%d]' % (w, k)) for k, h in enumerate(opt_list(t, 'header', w))]
        rows = []
        for r, row in enumerate(opt_list(t, 'rows', w)):
            if not isinstance(row, list):
                raise InputError('%srows[%d]: expected a list, got %s' % (w, r, _type(row)))
            rows.append([opt_str({'c': c}, 'c', '%srows[%d][%d]' % (w, r, k)) for k, c in enumerate(row)])
        out['tables'].append({'title': opt_str(t, 'title', w), 'header': header, 'rows': rows})
    return out


# ---------------------------------------------------------------------------------------------------- drawing helpers

def save(fig, path):
    fig.savefig(path, format='png', dpi=DPI, metadata=PNG_METADATA)
    plt.close(fig)


def thousands(n):
    return '{:,}'.format(n)


def ratio_text(r):
    if r == 0:
        return '0'
    if r >= 0.01:
        return '%.3g' % r
    return '%.2e' % r


def zero_floor(values):
    """Where a log axis ends below: a decade under the smallest positive value (1e-6 when there is none)."""
    pos = [v for v in values if v > 0]
    if not pos:
        return 1e-6, 1.0
    lo = 10.0 ** (math.floor(math.log10(min(pos))) - 1)
    hi = 10.0 ** (math.ceil(math.log10(max(pos))) + (1 if max(pos) < 1 else 0))
    return lo, max(hi, lo * 100)


class ZeroLogFormatter(mticker.LogFormatterSciNotation):
    """Log-axis labels that print '0' at the floor, where the zero ratios are drawn."""

    def __init__(self, floor):
        super().__init__()
        self.floor = floor

    def __call__(self, x, pos=None):
        if abs(x - self.floor) <= 1e-9 * self.floor:
            return '0'
        return super().__call__(x, pos)


def log_axis_with_zero(ax, which, floor, top):
    (ax.set_xscale if which == 'x' else ax.set_yscale)('log')
    axis = ax.xaxis if which == 'x' else ax.yaxis
    ticks = [10.0 ** e for e in range(int(round(math.log10(floor))) + 1, int(round(math.log10(top))) + 1)]
    if len(ticks) > 8:                                  # at most ~8 labelled decades
        step = math.ceil(len(ticks) / 8)
        ticks = ticks[::-1][::step][::-1]
    axis.set_major_locator(mticker.FixedLocator([floor] + ticks))
    axis.set_major_formatter(ZeroLogFormatter(floor))
    axis.set_minor_locator(mticker.NullLocator())


def truncated(cmap_name, lo=0.3, hi=1.0):
    base = plt.get_cmap(cmap_name)
    return mcolors.LinearSegmentedColormap.from_list('%s-t' % cmap_name, base(np.linspace(lo, hi, 256)))


# ---------------------------------------------------------------------------------------------------- failure maps

def count_norm(values):
    m = max(values) if values else 0
    if m >= 1000:
        return mcolors.LogNorm(vmin=1, vmax=m), True
    if m <= 1:
        return mcolors.Normalize(vmin=0.5, vmax=1.5), False
    return mcolors.Normalize(vmin=1, vmax=m), False


def failure_panel(fig, ax, obj, per_contact, cmap, label, total):
    pts = np.array(obj['points'], dtype=float)
    n = len(pts)
    cnt = np.array(per_contact if per_contact else [0] * n, dtype=float)
    dim = obj['dim']
    ax.set_title('%s: %s in total' % (label, thousands(total)), pad=10)
    if n == 0:
        ax.text(0.5, 0.5, 'no contact coordinates in the input', ha='center', va='center', transform=ax.transAxes)
        ax.set_axis_off()
        return
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    diag = float(np.linalg.norm(hi - lo)) or 1.0
    arrow = 0.09 * diag * min(1.0, math.sqrt(40.0 / n))  # shorter arrows when the contacts are dense
    nrm = None
    if obj['normals']:
        nrm = np.array(obj['normals'], dtype=float)
        length = np.linalg.norm(nrm, axis=1)
        length[length == 0] = 1.0
        nrm = nrm / length[:, None] * arrow
    zero = cnt == 0
    norm, is_log = count_norm([int(c) for c in cnt if c > 0])
    size = 70 if n <= 60 else (40 if n <= 250 else 18)
    if dim == 2:
        ring = np.vstack([pts, pts[:1]])
        ax.plot(ring[:, 0], ring[:, 1], '-', color='#b0b0b0', lw=1.0, zorder=1)
        if nrm is not None:
            ax.quiver(pts[:, 0], pts[:, 1], nrm[:, 0], nrm[:, 1], angles='xy', scale_units='xy', scale=1,
                      color='#555555', width=0.0025, headwidth=4, headlength=5, zorder=2)
        ax.scatter(pts[zero, 0], pts[zero, 1], s=size, c=ZERO_GREY, edgecolors='#909090', linewidths=0.6, zorder=3)
        sc = ax.scatter(pts[~zero, 0], pts[~zero, 1], s=size * 1.3, c=cnt[~zero], cmap=cmap, norm=norm,
                        edgecolors='black', linewidths=0.6, zorder=4)
        if n <= 40:                                    # contact indices, outside the object (against the normal)
            off = -nrm * 0.55 if nrm is not None else np.zeros_like(pts)
            for i in range(n):
                ax.text(pts[i, 0] + off[i, 0], pts[i, 1] + off[i, 1], str(i), fontsize=10, ha='center',
                        va='center', color='#333333', zorder=5)
        pad = 0.12 * diag
        ax.set_xlim(lo[0] - pad, hi[0] + pad)
        ax.set_ylim(lo[1] - pad, hi[1] + pad)
        ax.set_aspect('equal', adjustable='datalim')
        ax.set_xlabel('x')
        ax.set_ylabel('y')
        ax.tick_params(labelsize=10)
    else:
        ax.scatter(pts[zero, 0], pts[zero, 1], pts[zero, 2], s=size * 0.7, c=ZERO_GREY, edgecolors='#909090',
                   linewidths=0.4, depthshade=False)
        sc = ax.scatter(pts[~zero, 0], pts[~zero, 1], pts[~zero, 2], s=size, c=cnt[~zero], cmap=cmap, norm=norm,
                        edgecolors='black', linewidths=0.5, depthshade=False)
        if nrm is not None and n <= 400:
            ax.quiver(pts[:, 0], pts[:, 1], pts[:, 2], nrm[:, 0], nrm[:, 1], nrm[:, 2], color='#777777',
                      linewidth=0.6, arrow_length_ratio=0.3)
        mid, half = (lo + hi) / 2, max(float((hi - lo).max()) / 2, 1e-12) * 1.1
        ax.set_xlim(mid[0] - half, mid[0] + half)
        ax.set_ylim(mid[1] - half, mid[1] + half)
        ax.set_zlim(mid[2] - half, mid[2] + half)
        ax.set_box_aspect((1, 1, 1))
        ax.set_xlabel('x', labelpad=2)
        ax.set_ylabel('y', labelpad=2)
        ax.set_zlabel('z', labelpad=2)
        ax.tick_params(labelsize=9, pad=1)
        for a in (ax.xaxis, ax.yaxis, ax.zaxis):
            a.set_major_locator(mticker.MaxNLocator(5))
        ax.view_init(elev=22, azim=-60)
    ax.legend(handles=[Line2D([], [], ls='', marker='o', markersize=8, markerfacecolor=ZERO_GREY,
                              markeredgecolor='#909090', label='0 (in no faulting quadruple)')],
              loc='upper left', bbox_to_anchor=(0.0, -0.08) if dim == 2 else (0.0, 0.02), frameon=False,
              fontsize=10)
    cb = fig.colorbar(sc, ax=ax, shrink=0.8, pad=0.06 if dim == 3 else 0.03)
    if not (~zero).any():                            # keep the colour bar's room, so both panels have one size
        cb.ax.set_visible(False)
        txt = ax.text2D if dim == 3 else ax.text
        txt(0.5, 0.5 if dim == 2 else 0.9, 'no faults of this kind', transform=ax.transAxes, ha='center',
            va='center', fontsize=13, color='#555555',
            bbox=dict(boxstyle='round', facecolor='white', edgecolor='#cccccc'))
        return
    cb.set_label('faulting quadruples per contact' + (' (log)' if is_log else ''))
    if not is_log:
        cb.locator = mticker.MaxNLocator(integer=True, nbins=6)
        if norm.vmax <= 1.5:
            cb.set_ticks([1])
        cb.update_ticks()


def failure_map(obj, meth, path):
    three = obj['dim'] == 3
    fig = plt.figure(figsize=(15, 7.2))
    kw = {'projection': '3d'} if three else {}
    ax1 = fig.add_subplot(1, 2, 1, **kw)
    ax2 = fig.add_subplot(1, 2, 2, **kw)
    failure_panel(fig, ax1, obj, meth['fp_per_contact'], truncated('YlOrRd', 0.3), 'false positives (said fc)',
                  meth['fp'])
    failure_panel(fig, ax2, obj, meth['fn_per_contact'], truncated('YlGnBu', 0.3), 'false negatives (said not-fc)',
                  meth['fn'])
    extra = ', boundary faults %s' % thousands(meth['boundary']) if meth['boundary'] else ''
    mu = (', mu = %s' % obj['mu']) if obj['mu'] != '' else ''
    fig.suptitle('%s (%dD, %d contacts%s), method %s: FP %s, FN %s%s of %s queries'
                 % (obj['object'] or '?', obj['dim'], len(obj['points']), mu, meth['name'] or '?',
                    thousands(meth['fp']), thousands(meth['fn']), extra, thousands(obj['queries'])), y=0.975)
    if obj['file']:
        fig.text(0.5, 0.925, obj['file'], ha='center', fontsize=11, color='#555555')
    fig.subplots_adjust(left=0.05, right=0.97, bottom=0.12, top=0.86, wspace=0.18)
    save(fig, path)


# ---------------------------------------------------------------------------------------------------- fuzz classes

def method_colours(names):
    seen = []
    for n in names:
        if n not in seen:
            seen.append(n)
    return {n: METHOD_COLOURS[i % len(METHOD_COLOURS)] for i, n in enumerate(seen)}, seen


def fuzz_plot(classes, path):
    colours, order = method_colours([m['name'] for c in classes for m in c['methods']])
    bars = []                                           # per class: [(method, ratio or None, label)]
    for c in classes:
        row = []
        for m in c['methods']:
            faults = m['fp'] + m['fn']
            r = faults / c['queries'] if c['queries'] else None
            lab = '%s / %s' % (thousands(faults), thousands(c['queries'])) if c['queries'] else 'no queries'
            if m['failed']:
                lab += ', %s failed' % thousands(m['failed'])
            row.append((m['name'], r, lab))
        bars.append(row)
    ratios = [b[1] for row in bars for b in row if b[1] is not None]
    floor, top = zero_floor(ratios)
    right = max([floor * 1000] + [r * 300 for r in ratios])   # room for the labels right of the bars
    per = max(1, max((len(c['methods']) for c in classes), default=1))
    bar_h = 0.8 / per
    n_rows = len(classes) * per
    fig_h = min(40.0, max(4.5, 1.6 + 0.36 * n_rows + 0.25 * len(classes)))
    fig, ax = plt.subplots(figsize=(13, fig_h))
    yticks, ylabels = [], []
    for ci, c in enumerate(classes):
        k = len(bars[ci])
        for j, (name, r, lab) in enumerate(bars[ci]):
            y = ci + (j - (k - 1) / 2) * bar_h
            col = colours[name]
            if r is None:
                ax.text(floor * 1.15, y, 'n/a (%s)' % lab, va='center', fontsize=10, color='#555555')
            elif r == 0:
                ax.plot([floor], [y], marker='o', markersize=8, markerfacecolor='white', markeredgecolor=col,
                        markeredgewidth=1.8, ls='', clip_on=False, zorder=4)
                ax.text(floor * 1.35, y, '0  (%s)' % lab, va='center', fontsize=10, color='#333333')
            else:
                ax.barh(y, r - floor, left=floor, height=bar_h * 0.9, color=col, edgecolor='none', zorder=3)
                ax.text(r * 1.15, y, '%s  (%s)' % (ratio_text(r), lab), va='center', fontsize=10, color='#333333')
        yticks.append(ci)
        ylabels.append('%s\n%s queries' % (c['class'] or '?', thousands(c['queries'])))
    ax.set_yticks(yticks)
    ax.set_yticklabels(ylabels)
    ax.set_ylim(len(classes) - 0.5, -0.5)
    log_axis_with_zero(ax, 'x', floor, min(top, 1.0 if max(ratios, default=0) <= 1 else top,
                                           10.0 ** math.floor(math.log10(right))))
    ax.set_xlim(floor / 1.6, right)
    ax.axvline(floor, color='#999999', lw=0.8, ls=':', zorder=1)
    ax.grid(axis='x', which='major', color='#e5e5e5', zorder=0)
    ax.set_axisbelow(True)
    ax.set_xlabel('fault ratio = (false positives + false negatives) / queries   (log scale; "0" = no fault)')
    ax.set_title('Fuzz classes: fault ratio per class and method')
    ax.legend(handles=[Patch(color=colours[n], label=n) for n in order], title='method', loc='upper left',
              bbox_to_anchor=(1.01, 1.0), frameon=False)
    fig.tight_layout()
    save(fig, path)


# ---------------------------------------------------------------------------------------------------- precision sweep

# key, legend label, colour, line style, marker, a small x shift (so that equal values do not hide each other)
SWEEP_SERIES = [('faults', 'all faults', '#222222', '-', 'o', -0.07),
                ('rounding', 'rounding', '#e6550d', '--', 's', 0.0),
                ('algorithmic', 'algorithmic', '#6a51a3', ':', '^', 0.07)]


def sweep_plot(sweeps, path):
    allv = []
    for s in sweeps:
        for p in s['points']:
            if p['queries']:
                allv += [p[k] / p['queries'] for k, *_ in SWEEP_SERIES]
    floor, top = zero_floor(allv)
    n = len(sweeps)
    cols = min(n, 2)
    rows = math.ceil(n / cols)
    width = 15 if cols > 1 else 11
    fig, axes = plt.subplots(rows, cols, figsize=(width, 1.4 + 5.0 * rows), squeeze=False, sharey=True,
                             layout='constrained')
    for idx, s in enumerate(sweeps):
        ax = axes[idx // cols][idx % cols]
        pts = s['points']
        xs = list(range(len(pts)))
        for key, label, col, ls, mk, dx in SWEEP_SERIES:
            xv, yv, zx = [], [], []
            for x, p in zip(xs, pts):
                if not p['queries']:
                    continue
                r = p[key] / p['queries']
                xv.append(x + dx)
                yv.append(r if r > 0 else floor)
                if r == 0:
                    zx.append(x + dx)
            if xv:                                      # (an empty unclipped line would upset the layout)
                ax.plot(xv, yv, ls=ls, color=col, lw=2, marker=mk, markersize=7, label=label, clip_on=False,
                        zorder=3)
            if zx:
                ax.plot(zx, [floor] * len(zx), ls='', marker=mk, markersize=9, markerfacecolor='white',
                        markeredgecolor=col, markeredgewidth=1.8, clip_on=False, zorder=4)
        # where rounding faults vanish (from this precision on, every point has none)
        vanish = None
        for x, p in zip(xs, pts):
            if p['queries'] and p['rounding'] == 0:
                vanish = x if vanish is None else vanish
            elif p['queries']:
                vanish = None
        if vanish is not None and any(p['queries'] and p['rounding'] for p in pts[:vanish]):
            ax.axvline(vanish - 0.5, color='#e6550d', lw=1, ls='-.', alpha=0.6)
            ax.text(vanish - 0.45, top / 1.5, 'no rounding\nfaults from here', color='#b34000', fontsize=10,
                    va='top', ha='left')
        ax.set_xticks(xs)
        many = len(pts) > 10
        ax.set_xticklabels(['%s%s%d bits' % ((p['precision'] or '?') if many else
                                             '\n'.join((p['precision'] or '?').split()), ', ' if many else '\n',
                                             p['bits']) for p in pts],
                           rotation=40 if many else 0, ha='right' if many else 'center', fontsize=10.5)
        ax.set_xlim(-0.4, max(len(pts) - 0.6, 0.4))
        ax.set_title(s['method'] or '?', fontsize=13, pad=8)
        if s['what']:
            ax.text(0.5, 1.0, s['what'], transform=ax.transAxes, ha='center', va='bottom', fontsize=9.5,
                    color='#555555')
            ax.set_title(s['method'] or '?', fontsize=13, pad=22)
        ax.grid(axis='y', color='#e5e5e5')
        ax.set_axisbelow(True)
        if idx % cols == 0:
            ax.set_ylabel('fault ratio = faults / queries\n(log scale; "0" = no fault)')
        if not pts:
            ax.text(0.5, 0.5, 'no points', ha='center', va='center', transform=ax.transAxes)
    log_axis_with_zero(axes[0][0], 'y', floor, top)
    axes[0][0].set_ylim(floor / 1.8, top)
    for idx in range(n, rows * cols):
        axes[idx // cols][idx % cols].set_axis_off()
    handles = [Line2D([], [], color=c, ls=ls, marker=mk, lw=2, markersize=7, label=l)
               for _, l, c, ls, mk, _dx in SWEEP_SERIES]
    handles.append(Line2D([], [], ls='', marker='o', markersize=9, markerfacecolor='white', markeredgecolor='#444444',
                          markeredgewidth=1.8, label='hollow marker: ratio 0'))
    fig.legend(handles=handles, loc='outside lower center', ncol=len(handles), frameon=False)
    fig.suptitle('Precision sweep: fault ratio against mantissa bits (precisions equally spaced, by bits)')
    fig.get_layout_engine().set(h_pad=0.12, w_pad=0.15, hspace=0.04, wspace=0.04)
    save(fig, path)


# ---------------------------------------------------------------------------------------------------- HTML

CSS = """
body{font-family:-apple-system,"Segoe UI",Helvetica,Arial,sans-serif;margin:2em auto;max-width:1650px;
padding:0 1.5em;color:#222;line-height:1.45}
h1{font-size:1.7em;border-bottom:2px solid #ddd;padding-bottom:.3em}
h2{font-size:1.35em;margin-top:2em;border-bottom:1px solid #eee}
h3{font-size:1.1em}
table{border-collapse:collapse;margin:.5em 0 1.5em;font-size:.92em}
th,td{border:1px solid #ccc;padding:.25em .6em;text-align:left;vertical-align:top}
th{background:#f3f3f3}
tr:nth-child(even) td{background:#fafafa}
figure{margin:1.2em 0 2em}
figure img{max-width:100%;height:auto;border:1px solid #e3e3e3}
figcaption{font-size:.93em;color:#444;margin-top:.4em;max-width:1100px}
code{font-family:"DejaVu Sans Mono",Menlo,Consolas,monospace;font-size:.92em}
.examples a{margin-right:.6em}
:target{background:#fff4b8}
.muted{color:#777}
"""

SCRIPT = """
window.onerror = function (msg, src, line) {
  var el = document.body || document.documentElement;
  el.dataset.fcvError = String(msg) + (line ? ' (line ' + line + ')' : '');
};
window.addEventListener('load', function () {
  var imgs = document.getElementsByTagName('img');
  for (var i = 0; i < imgs.length; i++) {
    if (!imgs[i].complete || imgs[i].naturalWidth === 0) {
      document.body.dataset.fcvError = 'picture ' + imgs[i].getAttribute('alt') + ' did not decode';
      return;
    }
  }
  if (document.body.dataset.fcvError === undefined) document.body.dataset.fcvOk = "1";
});
"""

E = html.escape


def href_for(path):
    """A relative link to a reproducer, or None for anything that names a scheme (javascript:, http:, ...)."""
    if re.match(r'^[A-Za-z][A-Za-z0-9+.-]*:', path) or path.startswith('//'):
        return None
    return urllib.parse.quote(path, safe="/._-~+,=@")


def figure_html(png_bytes, name, caption_html):
    data = base64.b64encode(png_bytes).decode('ascii')
    return ('<figure id="%s">\n<img src="data:image/png;base64,%s" alt="%s">\n<figcaption>%s</figcaption>\n'
            '</figure>\n' % (E(name[:-4]), data, E(name), caption_html))


def table_html(t):
    out = []
    if t['title']:
        out.append('<h3>%s</h3>' % E(t['title']))
    out.append('<table>')
    if t['header']:
        out.append('<thead><tr>%s</tr></thead>' % ''.join('<th>%s</th>' % E(h) for h in t['header']))
    out.append('<tbody>')
    for row in t['rows']:
        out.append('<tr>%s</tr>' % ''.join('<td>%s</td>' % E(c) for c in row))
    out.append('</tbody></table>')
    return '\n'.join(out)


def write_report(doc, out, pictures, entries):
    """pictures: [(file name, caption html)]; entries: [(obj, meth, key)] for every object × method."""
    parts = ['<!DOCTYPE html>', '<html lang="en">', '<head>', '<meta charset="utf-8">',
             '<meta http-equiv="Content-Security-Policy" content="default-src \'none\'; img-src data:; '
             'style-src \'unsafe-inline\'; script-src \'unsafe-inline\'">',
             '<meta name="viewport" content="width=device-width, initial-scale=1">',
             '<title>%s</title>' % E(doc['title']), '<style>%s</style>' % CSS, '</head>', '<body>',
             '<script>%s</script>' % SCRIPT, '<h1>%s</h1>' % E(doc['title'])]
    if doc['tables']:
        parts.append('<h2 id="tables">Tables</h2>')
        parts += [table_html(t) for t in doc['tables']]
    parts.append('<h2 id="pictures">Pictures</h2>')
    if not pictures:
        parts.append('<p class="muted">No pictures: the input has no fault, no fuzz class and no sweep.</p>')
    for name, caption in pictures:
        parts.append(figure_html((out / name).read_bytes(), name, caption))
    parts.append('<h2 id="fault-examples">Fault examples</h2>')
    any_example = False
    mapped = {name[len('failure-map-'):-4] for name, _ in pictures if name.startswith('failure-map-')}
    for obj, meth, key in entries:
        if not meth['examples']:
            continue
        any_example = True
        back = (' <a class="muted" href="#failure-map-%s">(failure map)</a>' % key) if key in mapped else ''
        parts.append('<h3 id="examples-%s">%s, method %s%s</h3>' % (key, E(obj['object'] or '?'),
                                                                  E(meth['name'] or '?'), back))
        parts.append('<table><thead><tr><th>#</th><th>quadruple (contact indices)</th><th>oracle</th>'
                     '<th>method said</th><th>reproducer</th></tr></thead><tbody>')
        for k, e in enumerate(meth['examples'], 1):
            rep = e['reproducer']
            if rep:
                h = href_for(rep)
                rep_html = ('<a href="%s"><code>%s</code></a>' % (E(h), E(rep))) if h else '<code>%s</code>' % E(rep)
            else:
                rep_html = '<span class="muted">none</span>'
            parts.append('<tr id="fault-%s-%d"><td><a href="#fault-%s-%d">%d</a></td><td><code>[%s]</code></td>'
                         '<td>%s</td><td>%s</td><td>%s</td></tr>'
                         % (key, k, key, k, k, E(', '.join(str(q) for q in e['quad'])), E(e['oracle']),
                            E(e['said']), rep_html))
        parts.append('</tbody></table>')
    if not any_example:
        parts.append('<p class="muted">The input lists no fault example.</p>')
    parts += ['</body>', '</html>', '']
    (out / 'report.html').write_text('\n'.join(parts), encoding='utf-8')


# ---------------------------------------------------------------------------------------------------- main

def draw_all(doc, out):
    pictures, entries = [], []
    names = Names()
    for obj in doc['objects']:
        for meth in obj['methods']:
            key = names.take('%s-%s' % (slug(obj['object']), slug(meth['name'])))
            entries.append((obj, meth, key))
            faulty = (meth['fp'] + meth['fn'] + meth['boundary'] > 0 or any(meth['fp_per_contact'])
                      or any(meth['fn_per_contact']))
            if not faulty:
                continue
            name = 'failure-map-%s.png' % key
            failure_map(obj, meth, out / name)
            links = ''
            if meth['examples']:
                links = ' Examples: <span class="examples">%s</span>' % ''.join(
                    '<a href="#fault-%s-%d">%d</a>' % (key, k, k) for k in range(1, len(meth['examples']) + 1))
            caption = ('Failure map of <b>%s</b> (<code>%s</code>), method <b>%s</b>: each contact coloured by the '
                       'number of faulting quadruples it takes part in, false positives (method said fc, the oracle '
                       'not) left, false negatives right; grey = in none. FP %s, FN %s of %s queries.%s'
                       % (E(obj['object']), E(obj['file']), E(meth['name']), thousands(meth['fp']),
                          thousands(meth['fn']), thousands(obj['queries']), links))
            pictures.append((name, caption))
    if any(c['methods'] for c in doc['fuzz']):
        fuzz_plot(doc['fuzz'], out / 'fuzz-classes.png')
        pictures.append(('fuzz-classes.png',
                         'Fuzz classes: fault ratio (false positives + false negatives) / queries of each method on '
                         'each input class, log scale; a hollow circle at "0" marks a method without any fault on '
                         'that class.'))
    if any(s['points'] for s in doc['sweep']):
        sweep_plot([s for s in doc['sweep'] if s['points']], out / 'precision-sweep.png')
        pictures.append(('precision-sweep.png',
                         'Precision sweep: fault ratio of each swept method as its arithmetic gets more mantissa '
                         'bits; all faults (solid), rounding faults (dashed), algorithmic faults (dotted). Rounding '
                         'faults should vanish as bits grow; algorithmic faults stay. Hollow markers on "0" are '
                         'ratios of 0.'))
    write_report(doc, out, pictures, entries)


class Parser(argparse.ArgumentParser):
    def error(self, message):                          # one line, as fcv's own usage errors
        print('fcv: %s (see fcv_plots.py --help)' % message, file=sys.stderr)
        sys.exit(2)


def main(argv=None):
    ap = Parser(prog='fcv_plots.py', description='Draw the pictures and report.html of an fcv '
                                 'plots JSON (docs/cli.md §Pictures).')
    ap.add_argument('plots_json', metavar='PLOTS_JSON')
    ap.add_argument('--out', required=True, metavar='DIR', help='directory for the PNG files and report.html')
    a = ap.parse_args(argv)
    try:
        doc = read_document(a.plots_json)
    except InputError as e:
        print('fcv: %s:0: %s' % (a.plots_json, e), file=sys.stderr)
        return 2
    out = pathlib.Path(a.out)
    try:
        out.mkdir(parents=True, exist_ok=True)
        draw_all(doc, out)
    except OSError as e:
        where = e.filename if e.filename else a.out
        print('fcv: %s:0: cannot write file' % where, file=sys.stderr)
        return 2
    return 0


if __name__ == '__main__':
    sys.exit(main())
