"""fcv_client — the Python reference client of fcv's subprocess protocol (docs/external-methods.md §Subprocess
protocol): run your force-closure predicate as `fcv compare --method cmd:NAME='python3 your_predicate.py'`.

    import sys, fcv_client

    def my_batch_fc(contacts, quads):   # contacts: (n, 4) float64 (px py nx ny); quads: (count, 4) uint32
        ...                             # return count verdicts: 0 not FC, 1 FC, 2 failed (or bools)

    sys.exit(fcv_client.serve(planar=my_batch_fc))

serve() says hello (FCVH), then answers fcv's requests until FCVE:

- FCVS, a contact set: stored (your functions are not called); answered FCVA, with the wrenches of
  `wrenches(contacts)` when given (an (n, 3) float64 array fx fy torque, planar sets only; return None to report
  none for a set);
- FCVB, a batch: one call of `planar(contacts, quads)` (dim 2) or `spatial(contacts, mu, quads)` (dim 3; contacts
  (n, 6): px py pz nx ny nz) per batch, vectorised over the batch; answered FCVR;
- FCVE: serve() returns 0.

If your function raises or returns malformed verdicts, or a request is malformed, serve() sends FCVX with the
message (the traceback goes to standard error) and returns 1. The arrays passed to your functions are read-only;
`quads` is valid during the call only (its memory is reused for the next batch), `contacts` for the whole set.

Standard output is the protocol's: while serve() runs, `print()` and anything else written to sys.stdout goes to
standard error instead. Pure standard library and numpy; integers little-endian, reals IEEE-754 binary64.
"""
import struct
import sys
import traceback

import numpy as np

__all__ = ['serve', 'PROTOCOL_VERSION', 'NOT_FC', 'FC', 'FAILED']

PROTOCOL_VERSION = 1
NOT_FC, FC, FAILED = 0, 1, 2

_HELLO = struct.Struct('<4sIIII')    # FCVH version domains flags reserved
_SET = struct.Struct('<IIQd')        # after FCVS: dim reserved n mu
_SET_ANSWER = struct.Struct('<4sQQ')  # FCVA n w
_BATCH = struct.Struct('<QQ')        # after FCVB: batch count
_ANSWER = struct.Struct('<4sQQ')     # FCVR batch count
_ERROR = struct.Struct('<4sI')       # FCVX length


class _Eof(Exception):
    """fcv closed our standard input."""


class _ProtocolError(Exception):
    """A request that does not follow the protocol."""


class _CallbackError(Exception):
    """The user's function raised, or answered something malformed."""


def _read_into(stream, buf, first=False):
    """Fill the writable buffer `buf` completely. The stream ending first is _Eof when nothing of a message was
    read (`first`: `buf` is a message's tag), a protocol error otherwise."""
    view = memoryview(buf).cast('B')
    total, got = len(view), 0
    while got < total:
        k = stream.readinto(view[got:])
        if not k:
            if first and got == 0:
                raise _Eof('fcv closed the pipe (no FCVE)')
            raise _ProtocolError('fcv closed the pipe after %d of %d bytes of a message' % (got, total))
        got += k
    return buf


def _verdicts(result, count):
    """The user's verdicts as a (count,) uint8 array, checked: one per quadruple, each 0, 1 or 2."""
    v = np.asarray(result)
    if v.ndim != 1 or v.shape[0] != count:
        raise _CallbackError('the predicate returned verdicts of shape %s for a batch of %d quadruples'
                             % (v.shape, count))
    if v.dtype == np.bool_:
        return v.astype(np.uint8)
    if not np.issubdtype(v.dtype, np.integer):
        raise _CallbackError('the predicate returned verdicts of dtype %s (want integers 0, 1, 2 or bools)' % v.dtype)
    if count:
        bad = np.flatnonzero((v < 0) | (v > 2))
        if bad.size:
            raise _CallbackError('verdict %d of quadruple %d is not 0, 1 or 2' % (int(v[bad[0]]), int(bad[0])))
    return v.astype(np.uint8, copy=False)


def _wrenches(fn, contacts):
    """The user's wrenches of a planar set as n x 3 little-endian doubles, or None."""
    w = fn(contacts)
    if w is None:
        return None
    w = np.asarray(w)
    n = contacts.shape[0]
    if w.shape != (n, 3):
        raise _CallbackError('wrenches() returned shape %s for %d contacts (want (%d, 3))' % (w.shape, n, n))
    if not (np.issubdtype(w.dtype, np.floating) or np.issubdtype(w.dtype, np.integer)):
        raise _CallbackError('wrenches() returned dtype %s (want float64)' % w.dtype)
    return np.ascontiguousarray(w, dtype='<f8')


class _Server:
    def __init__(self, planar, spatial, wrenches, stdin, stdout):
        self.fns = {2: planar, 3: spatial}
        self.wrenches = wrenches
        self.inp, self.out = stdin, stdout
        self.tag = bytearray(4)
        self.head = bytearray(max(_SET.size, _BATCH.size))
        self.quads = bytearray(0)    # reused batch buffer, grown as needed
        self.answer = bytearray(0)   # reused FCVR buffer
        self.dim, self.contacts, self.mu = None, None, 0.0

    def send(self, *parts):
        for p in parts:
            self.out.write(p)
        self.out.flush()

    def hello(self):
        domains = (1 if self.fns[2] is not None else 0) | (2 if self.fns[3] is not None else 0)
        flags = 1 if self.wrenches is not None else 0
        self.send(_HELLO.pack(b'FCVH', PROTOCOL_VERSION, domains, flags, 0))

    def on_set(self):
        dim, _reserved, n, mu = _SET.unpack(_read_into(self.inp, memoryview(self.head)[:_SET.size]))
        if dim not in (2, 3):
            raise _ProtocolError('set of dim %d (want 2 or 3)' % dim)
        if self.fns[dim] is None:
            raise _ProtocolError('this client serves no %s sets (dim %d)' % ('planar' if dim == 2 else 'spatial', dim))
        contacts = np.empty((n, 2 * dim), dtype='<f8')
        _read_into(self.inp, contacts)
        contacts.flags.writeable = False
        self.dim, self.contacts, self.mu = dim, contacts, mu
        w = None
        if dim == 2 and self.wrenches is not None:
            try:
                w = _wrenches(self.wrenches, contacts)
            except _CallbackError:
                raise  # already a message of ours
            except Exception as e:
                raise _CallbackError('wrenches() raised %s: %s' % (type(e).__name__, e)) from e
        if w is None:
            self.send(_SET_ANSWER.pack(b'FCVA', n, 0))
        else:
            self.send(_SET_ANSWER.pack(b'FCVA', n, n), memoryview(w).cast('B'))

    def on_batch(self):
        number, count = _BATCH.unpack(_read_into(self.inp, memoryview(self.head)[:_BATCH.size]))
        if self.contacts is None:
            raise _ProtocolError('batch %d before any set' % number)
        size = 16 * count
        if len(self.quads) < size:
            self.quads = bytearray(size)
        _read_into(self.inp, memoryview(self.quads)[:size])
        quads = np.frombuffer(self.quads, dtype='<u4', count=4 * count).reshape(count, 4)
        quads.flags.writeable = False
        n = self.contacts.shape[0]
        top = int(quads.max()) if count else 0
        if top >= n:
            raise _ProtocolError('batch %d: contact index %d >= n = %d' % (number, top, n))
        fn = self.fns[self.dim]
        try:
            result = fn(self.contacts, quads) if self.dim == 2 else fn(self.contacts, self.mu, quads)
        except Exception as e:
            raise _CallbackError('%s raised %s: %s' % (getattr(fn, '__name__', 'the predicate'), type(e).__name__,
                                                        e)) from e
        v = _verdicts(result, count)
        if len(self.answer) < _ANSWER.size + count:
            self.answer = bytearray(_ANSWER.size + count)
        _ANSWER.pack_into(self.answer, 0, b'FCVR', number, count)
        np.frombuffer(self.answer, dtype=np.uint8, count=count, offset=_ANSWER.size)[:] = v
        self.send(memoryview(self.answer)[:_ANSWER.size + count])

    def run(self):
        self.hello()
        while True:
            tag = bytes(_read_into(self.inp, self.tag, first=True))
            if tag == b'FCVS':
                self.on_set()
            elif tag == b'FCVB':
                self.on_batch()
            elif tag == b'FCVE':
                return 0
            else:
                raise _ProtocolError('unknown request tag %r' % tag)


def serve(planar=None, spatial=None, wrenches=None, stdin=None, stdout=None):
    """Serve fcv's subprocess protocol until FCVE; return the exit status (0 after FCVE, 1 after an error).

    planar(contacts, quads) -> count verdicts: contacts an (n, 4) float64 array (px py nx ny), quads a (count, 4)
    uint32 array of ascending contact indices. spatial(contacts, mu, quads) -> count verdicts: contacts (n, 6)
    (px py pz nx ny nz), mu the friction coefficient. Verdicts: array-like of 0 (not FC), 1 (FC), 2 (your machinery
    failed), integers or bools. wrenches(contacts) -> an (n, 3) float64 array (fx fy torque) reported for every
    planar set (None: none for this set); giving it sets bit 0 of the hello's flags. At least one of planar and
    spatial. stdin/stdout: binary streams (default sys.stdin.buffer / sys.stdout.buffer).
    """
    if planar is None and spatial is None:
        raise ValueError('fcv_client.serve: give planar= or spatial= (or both)')
    inp = stdin if stdin is not None else sys.stdin.buffer
    out = stdout if stdout is not None else sys.stdout.buffer
    saved = sys.stdout
    if stdout is None:
        sys.stdout = sys.stderr  # stray print()s must not corrupt the protocol
    server = _Server(planar, spatial, wrenches, inp, out)
    try:
        return server.run()
    except _Eof as e:
        print('fcv_client: %s' % e, file=sys.stderr)
        return 1
    except BrokenPipeError:
        print('fcv_client: fcv closed the pipe', file=sys.stderr)
        return 1
    except Exception as e:  # a protocol error, the user's function, or our own failure (MemoryError, ...)
        if isinstance(e, _CallbackError) and e.__cause__ is not None:
            traceback.print_exception(type(e.__cause__), e.__cause__, e.__cause__.__traceback__, file=sys.stderr)
        msg = str(e) if isinstance(e, (_ProtocolError, _CallbackError)) else '%s: %s' % (type(e).__name__, e)
        body = msg.encode('utf-8', 'replace')
        try:
            server.send(_ERROR.pack(b'FCVX', len(body)), body)
        except (BrokenPipeError, OSError):
            print('fcv_client: %s' % msg, file=sys.stderr)
        return 1
    finally:
        sys.stdout = saved
