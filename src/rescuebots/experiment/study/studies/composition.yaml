name: composition
description: >-
  Teams of twelve: a lead all-rounder (it can move any part alone, so every team can finish) and
  eleven specialists, pushers, grippers and lifters in the shares of each cell (on a grid of
  fifths); the same fifty generated sites of eight parts as the team-size study.
question: >-
  Which mix of robot types finishes fastest at a fixed team size, and how much does a missing
  type cost?
base:
  generate: {seed: 3001, count: 50, parts: [8, 8]}
  team: {size: 12, lead: true}
factors:
  team.composition:
    - {pusher: 0, gripper: 0, lifter: 1}
    - {pusher: 0, gripper: 0.2, lifter: 0.8}
    - {pusher: 0, gripper: 0.4, lifter: 0.6}
    - {pusher: 0, gripper: 0.6, lifter: 0.4}
    - {pusher: 0, gripper: 0.8, lifter: 0.2}
    - {pusher: 0, gripper: 1, lifter: 0}
    - {pusher: 0.2, gripper: 0, lifter: 0.8}
    - {pusher: 0.2, gripper: 0.2, lifter: 0.6}
    - {pusher: 0.2, gripper: 0.4, lifter: 0.4}
    - {pusher: 0.2, gripper: 0.6, lifter: 0.2}
    - {pusher: 0.2, gripper: 0.8, lifter: 0}
    - {pusher: 0.4, gripper: 0, lifter: 0.6}
    - {pusher: 0.4, gripper: 0.2, lifter: 0.4}
    - {pusher: 0.4, gripper: 0.4, lifter: 0.2}
    - {pusher: 0.4, gripper: 0.6, lifter: 0}
    - {pusher: 0.6, gripper: 0, lifter: 0.4}
    - {pusher: 0.6, gripper: 0.2, lifter: 0.2}
    - {pusher: 0.6, gripper: 0.4, lifter: 0}
    - {pusher: 0.8, gripper: 0, lifter: 0.2}
    - {pusher: 0.8, gripper: 0.2, lifter: 0}
    - {pusher: 1, gripper: 0, lifter: 0}
trials: 20
seed: 2027
analysis: composition
