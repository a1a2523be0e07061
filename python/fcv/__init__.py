"""fcv in Python (docs/python.md).

So far the package holds the campaign driver (``fcv.campaign``: Dask-sharded ``report``, ``fuzz`` and ``gate``
runs that resume from a checkpoint directory). It drives the ``fcv`` executable; the compiled module of issue #18
is not built yet.
"""

__all__ = ['campaign']
