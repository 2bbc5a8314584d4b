name: patience-quick
description: The patience study in seconds (the smoke suite, two trials), for a first look and for the tests.
question: How much patience is right? (a quick look)
base:
  suite: smoke
factors:
  protocol.wait_patience: [50, 300, null]
  conflicts: [true, false]
series: conflicts
trials: 2
seed: 2027
measures: [time, completed, messages, deadlocked, waits_abandoned]
