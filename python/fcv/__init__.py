"""fcv in Python (docs/python.md): exact-arithmetic verification of grasp force-closure predicates.

The compiled module (``pip install .``, or PYTHONPATH=build/python for a build tree) gives fcv's own code in this
process: ``fcv.read_contacts``, ``fcv.contacts`` (from numpy), ``fcv.decide`` / ``fcv.decide_grasps`` (numpy
batches through any method, the exact paths included), ``fcv.enumerate``, ``fcv.compare`` (a Python callable as a
method: ``fcv.method``), ``fcv.certify`` (complete's certificates as Fractions), ``fcv.generate`` (the degeneracy
generators of ``fcv fuzz``). Two submodules drive the ``fcv`` executable instead and need no compiled module:

- ``fcv.campaign``: Dask-sharded ``report``, ``fuzz`` and ``gate`` runs that resume from a checkpoint directory;
- ``fcv.strategies``: hypothesis strategies of degenerate grasps with the exact verdict attached.
"""
from typing import Any

_API = ('NOT_FC', 'FC', 'FAILED', 'UNDECIDED', 'ContactSet', 'InputError', 'read_contacts', 'parse_contacts',
        'contacts', 'methods', 'MethodInfo', 'decide', 'decide_grasps', 'enumerate', 'quadruples', 'method',
        'PythonMethod', 'compare', 'CompareResult', 'MethodResult', 'Record', 'certify', 'Certificate', 'classes',
        'generate', 'set_threads', 'threads')
__all__ = list(_API) + ['campaign', 'strategies']


def __getattr__(name: str) -> Any:
    # The compiled API is imported on first use, so that fcv.campaign and fcv.strategies work without it.
    if name in _API:
        try:
            from . import _api
        except ImportError as e:
            raise ImportError('fcv.%s needs the compiled module fcv._core, which is not in %s (pip install . in the '
                              'repository, or PYTHONPATH=build/python after a build; docs/python.md): %s'
                              % (name, __path__[0], e)) from e
        return getattr(_api, name)
    if name in ('campaign', 'strategies'):
        import importlib
        return importlib.import_module('.' + name, __name__)
    raise AttributeError('module fcv has no attribute %r' % name)
