name: knowledge-quick
description: The knowledge study in seconds (the smoke suite, two trials, fewer levels), for a first look and for the tests.
question: What does the team's pooled knowledge hide? (a quick look)
base:
  suite: smoke
factors:
  communication.knowledge: [team, own]
  communication.loss: [0, 0.5]
series: communication.knowledge
trials: 2
seed: 2027
