name: team-size-quick
description: The team-size study in seconds (four sites, two trials, seven sizes), for a first look and for the tests.
question: What is the optimal number of robots? (a quick look)
base:
  generate: {seed: 3001, count: 4, parts: [8, 8]}
  team: {composition: {pusher: 0.25, gripper: 0.25, lifter: 0.25, allround: 0.25}, lead: true}
factors:
  team.size: [1, 2, 4, 8, 16, 32, 60]
trials: 2
seed: 2027
analysis: team-size
cost_per_robot: 10
