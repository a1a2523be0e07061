"""The in-process API of fcv (docs/python.md §Module), over the compiled module fcv._core.

Every decision is fcv's own C++ code, called once per numpy batch; this layer only converts arguments and wraps
results in dataclasses. Verdict codes (numpy uint8): NOT_FC 0, FC 1, FAILED 2 (the method's machinery failed and it
answered "not FC" by its rule), UNDECIDED 3 (an oracle that certified neither answer).
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, Callable, Iterable, Optional, Sequence, Union

import numpy as np

from . import _core

NOT_FC, FC, FAILED, UNDECIDED = 0, 1, 2, 3
ContactSet = _core.ContactSet
InputError = _core.InputError
ContactsLike = Union['_core.ContactSet', str, os.PathLike, np.ndarray]


def read_contacts(path: Union[str, os.PathLike]) -> ContactSet:
    """A contacts file (docs/formats.md §Contacts). A defect raises fcv.InputError('FILE:LINE: what is wrong')."""
    return _core.read_contacts(os.fspath(path))


def parse_contacts(text: str, name: str = '<text>') -> ContactSet:
    """A contacts file's text; errors name `name` and the line."""
    return _core.parse_contacts(text, name)


def contacts(rows: Any, mu: float = 0.0, object: str = 'array') -> ContactSet:
    """A contact set from an array of rows px py nx ny (planar) or px py pz nx ny nz (spatial), inward normals."""
    return _core.ContactSet(np.ascontiguousarray(rows, dtype=np.float64), float(mu), object)


def _set(c: ContactsLike) -> ContactSet:
    if isinstance(c, _core.ContactSet):
        return c
    if isinstance(c, (str, os.PathLike)):
        return read_contacts(c)
    return contacts(c)


def _quads(q: Any) -> np.ndarray:
    a = np.ascontiguousarray(q, dtype=np.uint32)
    if a.ndim != 2 or a.shape[1] != 4:
        raise ValueError('quads: an array of shape (K, 4), not %s' % (a.shape,))
    return a


@dataclass(frozen=True)
class MethodInfo:
    """One method of the registry (`fcv methods`)."""
    name: str
    tier: str
    contract: str
    domain: str
    source: str
    tags: tuple
    property: str
    available: bool
    why_unavailable: str
    exact_evaluation: bool
    certifies: bool


def methods() -> list[MethodInfo]:
    """Every method fcv knows, in registry order (Python methods registered in this process included)."""
    return [MethodInfo(**{**d, 'tags': tuple(d['tags'])}) for d in _core.methods()]


def decide(contacts: ContactsLike, method: str, quads: Any) -> np.ndarray:
    """The verdict codes of `method` on the quadruples (K×4, i < j < k < l) of one contact set: one C++ call."""
    return _core.decide(_set(contacts), _name(method), _quads(quads))


def decide_grasps(grasps: Any, method: str, mu: float = 0.0) -> np.ndarray:
    """The verdict codes of `method` on K grasps given as their contacts, an array K×4×4 (planar) or K×4×6
    (spatial, friction coefficient mu)."""
    return _core.decide_grasps(np.ascontiguousarray(grasps, dtype=np.float64), _name(method), float(mu))


def enumerate(contacts: ContactsLike, method: str) -> np.ndarray:
    """The FC quadruples of every C(n,4) by `method`, lexicographic order (as `fcv enumerate`), shape (M, 4)."""
    return _core.enumerate(_set(contacts), _name(method))


def quadruples(n: int) -> np.ndarray:
    """Every quadruple of n contacts in colex order (the order of a whole-set compare's verdicts), shape (C(n,4), 4):
    by l, then k, then j, then i."""
    blocks = []
    for k in range(2, n - 1):
        i, j = np.triu_indices(k, 1)
        order = np.lexsort((i, j))
        pairs = np.stack([i[order], j[order]], axis=1).astype(np.uint32)
        blocks.append((k, pairs))
    out = []
    for l in range(3, n):
        for k, pairs in blocks[:l - 2]:
            blk = np.empty((len(pairs), 4), dtype=np.uint32)
            blk[:, :2], blk[:, 2], blk[:, 3] = pairs, k, l
            out.append(blk)
    return np.concatenate(out) if out else np.empty((0, 4), dtype=np.uint32)


# --- Python callables as methods -------------------------------------------------------------------------------

@dataclass(frozen=True)
class PythonMethod:
    """A Python predicate registered as an fcv method. `fn(batch)` (planar) or `fn(batch, mu)` (spatial) gets a
    float64 array K×4×(2·dim) (rows px py [pz] nx ny [nz]) and returns K booleans (True: FC), or codes 0/1/2."""
    name: str
    fn: Callable = field(repr=False)
    dim: int = 2
    contract: str = 'decides-fc'


_CONTRACTS = {'decides-fc': 'decides-fc', 'decides-FC': 'decides-fc', 'necessary': 'necessary',
              'sufficient': 'sufficient'}


def method(fn: Optional[Callable] = None, *, name: Optional[str] = None, dim: int = 2,
           contract: str = 'decides-fc', can_fail: bool = False):
    """Registers a Python predicate as a method (usable as a decorator). Compare, decide and enumerate then run
    it like any of fcv's methods, in this process, on numpy batches of up to 65536 grasps."""
    def make(f: Callable) -> PythonMethod:
        if dim not in (2, 3):
            raise ValueError('dim is 2 or 3')
        if contract not in _CONTRACTS:
            raise ValueError('contract is decides-fc, necessary or sufficient, not %r' % contract)
        m = PythonMethod(name or f.__name__, f, dim, _CONTRACTS[contract])
        _core.register_callable(m.name, _adapter(m), dim, m.contract, 'Python callable %s.%s' % (
            getattr(f, '__module__', '?'), getattr(f, '__qualname__', m.name)), can_fail)
        return m
    return make(fn) if fn is not None else make


def _adapter(m: PythonMethod) -> Callable:
    def call(batch: np.ndarray, mu: float) -> np.ndarray:
        r = np.asarray(m.fn(batch, mu) if m.dim == 3 else m.fn(batch))
        if r.shape != (batch.shape[0],):
            raise ValueError('method %s returned shape %s for a batch of %d grasps' % (m.name, r.shape, batch.shape[0]))
        if r.dtype == bool:
            return r.astype(np.uint8)
        if not np.issubdtype(r.dtype, np.integer) or r.size and (r.min() < 0 or r.max() > 2):
            raise ValueError('method %s: verdicts are booleans or codes 0, 1, 2' % m.name)
        return np.ascontiguousarray(r, dtype=np.uint8)
    return call


def _name(m: Union[str, PythonMethod, Callable]) -> str:
    if isinstance(m, str):
        return m
    if isinstance(m, PythonMethod):
        return m.name
    if callable(m):
        return method(m).name
    raise TypeError('a method is a name, an fcv.PythonMethod or a callable, not %r' % (m,))


# --- compare ---------------------------------------------------------------------------------------------------

class Record:
    """A JSON object of an fcv document with its fields as attributes (nested objects are Records too)."""
    __slots__ = ('_d',)

    def __init__(self, d: dict):
        object.__setattr__(self, '_d', d)

    def __getattr__(self, k: str) -> Any:
        try:
            return _wrap(self._d[k])
        except KeyError:
            raise AttributeError(k) from None

    def __setattr__(self, k, v):
        raise AttributeError('a Record is read-only')

    def __repr__(self):
        return 'Record(%s)' % ', '.join('%s=%r' % kv for kv in self._d.items())

    def __eq__(self, o):
        return isinstance(o, Record) and self._d == o._d

    def fields(self) -> dict:
        return dict(self._d)


def _wrap(v: Any) -> Any:
    if isinstance(v, dict) and all(isinstance(k, str) and k.isidentifier() for k in v):
        return Record(v)
    return v


@dataclass(frozen=True)
class MethodResult:
    """One method of a comparison: the compare JSON's entry (docs/cli.md §compare JSON) — every field of it is an
    attribute, the ones below typed — and the method's verdict code on every query."""
    name: str
    tier: str
    contract: str
    source: str
    fc: int
    false_positive: int
    false_negative: int
    fault_ratio: float
    seconds: Optional[float]
    verdicts: Optional[np.ndarray] = field(repr=False, compare=False)
    fields: dict = field(repr=False)

    def __getattr__(self, k: str) -> Any:
        d = object.__getattribute__(self, 'fields')
        if k in d:
            return _wrap(d[k])
        raise AttributeError(k)


@dataclass(frozen=True)
class CompareResult:
    """A comparison: the compare JSON's top level as attributes (input, queries, oracle, oracle_fc, …), `methods`
    as MethodResults, the oracle's verdict codes, and the queries (None: every quadruple, colex order —
    fcv.quadruples(n) lists them)."""
    input: Record
    queries: int
    oracle: str
    oracle_fc: int
    methods: list
    oracle_verdicts: Optional[np.ndarray] = field(repr=False, compare=False)
    quads: Optional[np.ndarray] = field(repr=False, compare=False)
    checked_ok: bool = True
    document: dict = field(repr=False, default_factory=dict)
    json: str = field(repr=False, default='')

    def __getattr__(self, k: str) -> Any:
        d = object.__getattribute__(self, 'document')
        if k in d:
            return _wrap(d[k])
        raise AttributeError(k)

    def method(self, name: str) -> MethodResult:
        for m in self.methods:
            if m.name == name:
                return m
        raise KeyError(name)


def compare(contacts: ContactsLike, methods: Sequence[Union[str, PythonMethod, Callable]],
            oracle: Optional[str] = None, sample: Optional[int] = None, seed: int = 1, quads: Any = None,
            check_oracles: bool = False, verdicts: bool = True, progress: bool = False,
            timing: bool = True) -> CompareResult:
    """`fcv compare` in this process: every method beside the oracle (default: the domain's judge) on every
    quadruple, a sample of `sample` (seed `seed`), or the given quads. The same counts and JSON as the CLI."""
    names = [_name(m) for m in methods]
    text, codes, oracle_codes, qs, ok = _core.compare(
        _set(contacts), names, oracle or '', int(sample or 0), int(seed),
        None if quads is None else _quads(quads), verdicts, check_oracles, progress, timing)
    doc = json.loads(text)
    ms = [MethodResult(d['name'], d['tier'], d['contract'], d['source'], d['fc'], d['false_positive'],
                       d['false_negative'], d['fault_ratio'], d.get('seconds'), v, d) for d, v in zip(doc['methods'], codes)]
    return CompareResult(Record(doc['input']), doc['queries'], doc['oracle'], doc['oracle_fc'], ms, oracle_codes, qs,
                         ok, doc, text)


# --- certificates, generators ----------------------------------------------------------------------------------

@dataclass(frozen=True)
class Certificate:
    """complete's certificate of one grasp (docs/formats.md §Certificates), numbers as exact Fractions: `forces`
    (fc: one force per contact), `direction` (not-fc: a wrench direction (a, b)), neither for undecided."""
    quad: tuple
    verdict: str
    stage: str
    forces: Optional[tuple] = None
    direction: Optional[tuple] = None


_VERDICT_NAMES = {0: 'not-fc', 1: 'fc', 2: 'failed', 3: 'undecided'}


def certify(contacts: ContactsLike, quads: Any, max_bits: int = 256) -> list[Certificate]:
    """complete's verdicts with certificates on the quadruples of a spatial contact set (max_bits: 53, 113 or 256,
    its last stage)."""
    q = _quads(quads)
    out = []
    for row, (code, stage, text) in zip(q, _core.certify(_set(contacts), q, 'complete', int(max_bits))):
        d = json.loads(text) if text else {}
        forces = tuple(tuple(Fraction(x) for x in f) for f in d['forces']) if 'forces' in d else None
        direction = tuple(Fraction(x) for x in d['direction']) if 'direction' in d else None
        out.append(Certificate(tuple(int(x) for x in row), _VERDICT_NAMES[code], stage, forces, direction))
    return out


def classes(dim: int = 2, whole: bool = False) -> list[tuple]:
    """The degeneracy classes of `fcv fuzz` (name, what it makes); whole=True the planar whole-set classes."""
    return _core.classes(dim, whole)


def generate(klass: str, seed: int, count: int = 1, dim: int = 2, whole: bool = False) -> list[ContactSet]:
    """`count` contact sets of one degeneracy class, decoded one after another from SplitMix64(seed)'s words — the
    sets of one `fcv fuzz` batch with that seed."""
    return _core.generate(klass, int(seed) & (2**64 - 1), int(count), int(dim), bool(whole))


def set_threads(k: int) -> None:
    """Threads of fcv's parallel loops (0: the hardware's)."""
    _core.set_threads(int(k))


def threads() -> int:
    return _core.threads()


__all__ = ['NOT_FC', 'FC', 'FAILED', 'UNDECIDED', 'ContactSet', 'InputError', 'read_contacts', 'parse_contacts',
           'contacts', 'methods', 'MethodInfo', 'decide', 'decide_grasps', 'enumerate', 'quadruples', 'method',
           'PythonMethod', 'compare', 'CompareResult', 'MethodResult', 'Record', 'certify', 'Certificate', 'classes',
           'generate', 'set_threads', 'threads']
