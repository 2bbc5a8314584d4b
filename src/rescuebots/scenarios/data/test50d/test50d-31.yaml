name: test50d-31
description: 'generated: graph chain, 7 robots, 5 parts, 4 obstacles, 2 moving'
goal:
  position: [32.54, 40.46]
  radius: 5.04
obstacles:
- id: b0
  shape: rect
  min: [8.63, 56.32]
  max: [17.11, 65.06]
- id: b1
  shape: rect
  min: [75.23, 44.34]
  max: [88.42, 55.31]
- id: b2
  shape: rect
  min: [57.23, 42.23]
  max: [65.45, 47.24]
- id: b3
  shape: rect
  min: [64.64, 86.62]
  max: [75.76, 91.3]
dynamic_obstacles:
- id: d0
  position: [66.77, 8.89]
  radius: 1.36
  speed: 0.74
  heading: -2.75
  motion: random_walk
- id: d1
  position: [81.31, 64.08]
  radius: 2.19
  speed: 0.66
  heading: 2.16
  motion: random_walk
robots:
- id: allround-0
  position: [71.12, 71.98]
  heading: -2.08
  speed: 1.04
  turn_rate: 0.71
  capabilities: [push, grip, lift]
  capacity: 2.04
  operating_cost: 3.07
  detection_range: 6.93
- id: gripper-1
  position: [25.51, 63.07]
  heading: 0.55
  speed: 1.3
  turn_rate: 0.71
  capabilities: [grip]
  capacity: 1.27
  operating_cost: 0.97
  detection_range: 11.53
- id: pusher-2
  position: [33.14, 93.52]
  heading: 2.06
  speed: 0.86
  turn_rate: 0.75
  capabilities: [push]
  capacity: 2.15
  operating_cost: 1.05
  detection_range: 12.35
- id: lifter-3
  position: [22.24, 25.04]
  heading: -3.06
  speed: 0.83
  turn_rate: 0.33
  capabilities: [lift, push]
  capacity: 4.07
  operating_cost: 1.97
  detection_range: 6.49
- id: allround-4
  position: [78.63, 41.98]
  heading: -2.81
  speed: 0.85
  turn_rate: 0.33
  capabilities: [push, grip, lift]
  capacity: 2.74
  operating_cost: 2.78
  detection_range: 9.23
- id: lifter-5
  position: [71.3, 61.2]
  heading: 0.55
  speed: 0.95
  turn_rate: 0.68
  capabilities: [lift, push]
  capacity: 3.27
  operating_cost: 2.09
  detection_range: 11.18
- id: pusher-6
  position: [24.12, 61.61]
  heading: 2.95
  speed: 0.88
  turn_rate: 0.77
  capabilities: [push]
  capacity: 3.66
  operating_cost: 0.94
  detection_range: 12.14
parts:
- id: p0
  position: [50.56, 67.81]
  radius: 1.27
  weight: 3.17
  effort: 0.6
  capability: push
- id: p1
  position: [54.9, 72.32]
  radius: 0.71
  weight: 1.77
  effort: 1.72
  capability: grip
- id: p2
  position: [88.67, 16.13]
  radius: 0.71
  weight: 1.07
  effort: 1.29
  capability: push
- id: p3
  position: [58.62, 90.22]
  radius: 0.54
  weight: 4.07
  effort: 1.01
  capability: grip
- id: p4
  position: [28.09, 61.56]
  radius: 0.69
  weight: 6.3
  effort: 0.74
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
