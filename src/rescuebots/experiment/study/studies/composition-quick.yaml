name: composition-quick
description: The composition study in seconds (four sites, two trials, six mixes), for a first look and for the tests.
question: Which mix of robot types finishes fastest? (a quick look)
base:
  generate: {seed: 3001, count: 4, parts: [8, 8]}
  team: {size: 12, lead: true}
factors:
  team.composition:
    - {pusher: 0, gripper: 0, lifter: 1}
    - {pusher: 0, gripper: 0.4, lifter: 0.6}
    - {pusher: 0, gripper: 0.6, lifter: 0.4}
    - {pusher: 0, gripper: 1, lifter: 0}
    - {pusher: 0.2, gripper: 0.2, lifter: 0.6}
    - {pusher: 0.2, gripper: 0.4, lifter: 0.4}
trials: 2
seed: 2027
analysis: composition
