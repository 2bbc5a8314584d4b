name: patience
description: >-
  The paper's fifty scenarios with a robot's patience at a part, wait_patience (the steps a robot
  waits for helpers before it gives the part up), from 50 steps to none (it waits for ever, as in
  the paper), with conflict resolution on and off.
question: >-
  Robots that wait for ever can deadlock (everyone waiting at a part too heavy alone): how much
  patience is right, and what does giving up cost?
base:
  suite: paper50
factors:
  protocol.wait_patience: [50, 100, 200, 300, 400, 800, 1600, null]
  conflicts: [true, false]
series: conflicts
trials: 20
seed: 2027
measures: [time, completed, messages, deadlocked, waits_abandoned]
