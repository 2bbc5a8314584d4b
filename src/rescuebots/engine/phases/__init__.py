"""The phases of one mission step, one module each, in the order the step runs them (MODEL.md 2-10).

:mod:`.faults` (robots fail and recover), :mod:`.messages` (delivery of the messages sent last
step, and the choice of recipients of this step's), :mod:`.allocation` (the immune protocol:
calls answered by bids, bids resolved, claims; the seam another allocation policy implements),
:mod:`.sensing` (debris and parts in range, the robots' own knowledge), :mod:`.movement`
(search, approach, arrival, waiting, steering and navigation), :mod:`.transport` (parts pushed to
the goal, aid calls, delivery and the task graph), :mod:`.dynamic` (moving obstacles) and
:mod:`.record` (the trace). :mod:`rescuebots.engine.mission` calls them in order; every phase is
plain ``@njit`` code over the records of :mod:`rescuebots.engine.state`, which it receives as
borrowed handles (:mod:`rescuebots.engine.borrowed`).
"""
