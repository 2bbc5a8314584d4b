name: failures
description: >-
  Teams of twelve (a lead all-rounder and eleven robots of the four types in equal shares) on the
  fifty generated sites; k robots, chosen at random, fail for good at a step drawn uniformly in
  the first 400 (the missions take about 300 without failures). Three kinds of fault: a robot
  that stops (it drops its part and falls silent), a partial fault where it keeps working but its
  transmitter is down (mute: it sends and relays nothing, and still hears), and one whose carrying
  capacity halves.
question: >-
  The immune lineage is about fault tolerance: how many missions survive k failures, how much
  time do they cost, and how do the partial faults compare with a robot that stops?
base:
  generate: {seed: 3001, count: 50, parts: [8, 8]}
  team: {size: 12, lead: true}
  scenario: {faults: {window: [1, 400]}}
factors:
  faults.kind: [stop, mute, halve]
  faults.count: [0, 1, 2, 3, 4, 5, 6]
series: faults.kind
trials: 20
seed: 2027
measures: [time, completed, messages, delivered]
analysis: failures
