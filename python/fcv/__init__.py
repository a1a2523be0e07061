"""fcv in Python (docs/python.md).

So far the package holds, driving the ``fcv`` executable ($FCV_BIN, else ``fcv`` on PATH):

- ``fcv.campaign``: Dask-sharded ``report``, ``fuzz`` and ``gate`` runs that resume from a checkpoint directory;
- ``fcv.strategies``: hypothesis strategies of degenerate grasps with the exact verdict attached.

The compiled module (numpy batches through every exact path, a Python callable as a method) is not built yet.
"""

__all__ = ['campaign', 'strategies']
