name: knowledge
description: >-
  The paper's fifty scenarios with each robot's own knowledge (its own debris map, its own view of
  the deliveries and priorities, learnt from messages that go through the channel) against the
  team's pooled knowledge (one map, the true deliveries: the idealised case), under message
  loss from 0 to 50% and with global messaging or a range of 25 units (MODEL.md 14).
question: >-
  What does the idealised pooled knowledge of the team hide? How much do robots that know only
  what they sensed or heard lose, and how does that grow with lossy or short-range messaging?
base:
  suite: paper50
factors:
  communication.knowledge: [team, own]
  communication.loss: [0, 0.1, 0.3, 0.5]
  communication.range: [25, null]
series: communication.knowledge
trials: 20
seed: 2027
measures: [time, completed, messages, deadlocked]
