name: team-size
description: >-
  Generated sites of 100 x 100 units with eight parts each (the paper's generator, debris and all);
  the team rebuilt at every size from the four robot types in equal shares, with a lead all-rounder
  able to move any part alone, so that a team of one can finish and T(1) exists. Nested teams: the
  team of N + 1 is the team of N and one robot more.
question: >-
  The paper's future work: what is the optimal number of robots? How does mission time fall with
  the team, and beyond which size does one robot more save less than it costs?
base:
  generate: {seed: 3001, count: 50, parts: [8, 8]}
  team: {composition: {pusher: 0.25, gripper: 0.25, lifter: 0.25, allround: 0.25}, lead: true}
factors:
  team.size: [1, 2, 3, 4, 6, 8, 10, 12, 16, 20, 24, 32, 40, 48, 60, 80, 100, 150, 200, 300]
trials: 20
chunk_trials: 10
seed: 2027
measures: [time, completed, messages, deadlocked]
analysis: team-size
cost_per_robot: 10
