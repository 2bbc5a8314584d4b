name: ablation-quick
description: The ablation study in seconds (the smoke suite, two trials), for a first look and for the tests.
question: Which terms of the cost function do the missions depend on? (a quick look)
base:
  suite: smoke
factors:
  weights: [intuitive, "intuitive:distance=0", "intuitive:priority=0"]
trials: 2
seed: 2039
measures: [time, completed, messages]
