name: small-15
description: 'generated: graph none, 3 robots, 3 parts, 2 obstacles, 1 moving'
goal:
  position: [68.86, 53.47]
  radius: 6.72
obstacles:
- id: c0
  shape: circle
  position: [36.84, 32.59]
  radius: 3.02
- id: c1
  shape: circle
  position: [74.53, 19.41]
  radius: 5.51
dynamic_obstacles:
- id: d0
  position: [54.72, 31.4]
  radius: 1.22
  speed: 0.38
  heading: 2.0
  motion: random_walk
robots:
- id: lifter-0
  position: [3.1, 28.25]
  heading: 2.32
  speed: 0.81
  turn_rate: 0.53
  capabilities: [lift, push]
  capacity: 3.54
  operating_cost: 2.1
  detection_range: 6.5
- id: pusher-1
  position: [73.49, 39.19]
  heading: -1.76
  speed: 1.27
  turn_rate: 0.66
  capabilities: [push]
  capacity: 2.49
  operating_cost: 0.97
  detection_range: 7.22
- id: gripper-2
  position: [6.71, 25.99]
  heading: 1.75
  speed: 1.18
  turn_rate: 0.54
  capabilities: [grip]
  capacity: 1.16
  operating_cost: 0.84
  detection_range: 13.7
parts:
- id: p0
  position: [11.94, 14.82]
  radius: 0.84
  weight: 1.29
  effort: 1.01
  capability: push
- id: p1
  position: [27.77, 37.5]
  radius: 0.78
  weight: 0.44
  effort: 1.71
  capability: grip
- id: p2
  position: [45.47, 21.79]
  radius: 0.77
  weight: 0.56
  effort: 0.51
  capability: grip
