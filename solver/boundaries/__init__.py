"""Design-space boundaries: where each state of the pump begins and ends as one or two design
parameters move (events along a parameter, continuation of orbit branches, two-parameter curves).

:mod:`.params` maps a pump and one named parameter (a model key or a design key) to the
non-dimensional models along that parameter; the other modules build on it.
"""
