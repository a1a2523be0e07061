"""Property-testing your own predicate against fcv's exact verdicts, in three lines (docs/python.md §Strategies).
Run from this directory with fcv's python/ on PYTHONPATH and FCV_BIN naming fcv:

    PYTHONPATH=../../python FCV_BIN=../../build/fcv python -m pytest -q

It fails: hypothesis finds a degenerate grasp on which the float convex hull answers wrongly, and shrinks it."""
from hypothesis import given, settings

import fcv.strategies
from scipy_predicate import scipy_fc


@settings(max_examples=3000, deadline=None)
@given(fcv.strategies.planar_grasps(classes=['nudged-exact', 'rational-rotation', 'mirrored-repeated']))
def test_scipy_hull_agrees_with_the_exact_verdict(g):
    assert scipy_fc(g.contacts) == g.exact
