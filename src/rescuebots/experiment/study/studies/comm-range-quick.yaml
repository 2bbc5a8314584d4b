name: comm-range-quick
description: The communication study in seconds (the smoke suite, two trials, fewer levels), for a first look and for the tests.
question: How much does a limited communication range cost? (a quick look)
base:
  suite: smoke
factors:
  communication.range: [10, null]
  communication.relay: [false, true]
  communication.loss: [0, 0.5]
  allocator: [immune, greedy]
series: allocator
trials: 2
seed: 2027
