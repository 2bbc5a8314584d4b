name: small-06
description: 'generated: graph star, 4 robots, 3 parts, 3 obstacles, 1 moving'
goal:
  position: [40.22, 55.54]
  radius: 6.71
obstacles:
- id: c0
  shape: circle
  position: [15.55, 30.83]
  radius: 4.48
- id: b1
  shape: rect
  min: [30.36, 31.95]
  max: [43.42, 35.12]
- id: b2
  shape: rect
  min: [80.82, 6.37]
  max: [84.97, 15.05]
dynamic_obstacles:
- id: d0
  position: [43.88, 51.2]
  radius: 1.51
  speed: 0.29
  heading: -2.6
  motion: random_walk
robots:
- id: gripper-0
  position: [4.72, 71.4]
  heading: 0.79
  speed: 1.58
  turn_rate: 0.45
  capabilities: [grip]
  capacity: 1.19
  operating_cost: 0.82
  detection_range: 11.11
- id: lifter-1
  position: [34.53, 16.94]
  heading: -0.58
  speed: 0.67
  turn_rate: 0.33
  capabilities: [lift, push]
  capacity: 4.11
  operating_cost: 1.87
  detection_range: 12.7
- id: allround-2
  position: [36.28, 43.08]
  heading: 2.83
  speed: 0.96
  turn_rate: 0.35
  capabilities: [push, grip, lift]
  capacity: 2.3
  operating_cost: 3.09
  detection_range: 11.96
- id: pusher-3
  position: [86.51, 36.61]
  heading: -1.4
  speed: 0.8
  turn_rate: 0.59
  capabilities: [push]
  capacity: 3.3
  operating_cost: 0.82
  detection_range: 10.31
parts:
- id: p0
  position: [35.13, 4.06]
  radius: 1.42
  weight: 3.26
  effort: 1.25
  capability: push
- id: p1
  position: [51.58, 40.6]
  radius: 0.98
  weight: 1.61
  effort: 1.91
  capability: push
- id: p2
  position: [11.34, 66.72]
  radius: 1.14
  weight: 2.01
  effort: 0.9
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
