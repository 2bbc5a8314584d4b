"""No policy of its own: the robots of a mission driven from outside (:mod:`rescuebots.env`).

It defines no hook (:data:`rescuebots.engine.allocators.registry.HOOKS`): robots answer no call,
pick no part they sense and settle nothing; they search until an order (``orders.order``, carried out
by :func:`rescuebots.engine.phases.allocation.obey`) sends them. Alone it delivers nothing, so it
is not offered to users (``listed=False``); the learning environment's ``allocator="none"`` is it.
"""
