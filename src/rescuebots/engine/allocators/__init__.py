"""Allocation policies: who goes for which part. The interface they implement, and how one is
chosen, is :mod:`rescuebots.engine.phases.allocation`; :mod:`.immune` is the paper's method and
:mod:`.greedy` the first baseline."""
