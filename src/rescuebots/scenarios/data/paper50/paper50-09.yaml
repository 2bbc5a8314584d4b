name: paper50-09
description: 'generated: graph star, 8 robots, 4 parts, 10 obstacles, 3 moving'
goal:
  position: [60.64, 40.98]
  radius: 5.79
obstacles:
- id: c0
  shape: circle
  position: [30.42, 32.73]
  radius: 2.43
- id: b1
  shape: rect
  min: [80.87, 68.24]
  max: [90.77, 71.17]
- id: c2
  shape: circle
  position: [51.44, 21.96]
  radius: 5.26
- id: c3
  shape: circle
  position: [18.16, 27.66]
  radius: 4.01
- id: c4
  shape: circle
  position: [26.56, 65.26]
  radius: 5.29
- id: c5
  shape: circle
  position: [53.63, 57.3]
  radius: 4.89
- id: b6
  shape: rect
  min: [72.83, 51.93]
  max: [86.26, 60.26]
- id: b7
  shape: rect
  min: [64.52, 5.52]
  max: [77.98, 8.88]
- id: b8
  shape: rect
  min: [15.36, 11.04]
  max: [28.71, 21.97]
- id: b9
  shape: rect
  min: [87.13, 25.7]
  max: [98.72, 36.76]
dynamic_obstacles:
- id: d0
  position: [21.34, 78.8]
  radius: 1.41
  speed: 0.25
  heading: 2.94
  motion: random_walk
- id: d1
  position: [90.04, 53.76]
  radius: 2.02
  speed: 0.59
  heading: 2.6
  motion: random_walk
- id: d2
  position: [93.81, 85.24]
  radius: 1.78
  speed: 0.49
  heading: -2.7
robots:
- id: lifter-0
  position: [41.06, 78.14]
  heading: 1.99
  speed: 0.77
  turn_rate: 0.43
  capabilities: [lift, push]
  capacity: 4.75
  operating_cost: 1.64
  detection_range: 7.93
- id: lifter-1
  position: [22.33, 84.33]
  heading: 0.09
  speed: 0.65
  turn_rate: 0.34
  capabilities: [lift, push]
  capacity: 5.6
  operating_cost: 2.21
  detection_range: 9.15
- id: pusher-2
  position: [65.28, 85.43]
  heading: -1.44
  speed: 0.9
  turn_rate: 0.45
  capabilities: [push]
  capacity: 2.55
  operating_cost: 0.99
  detection_range: 8.73
- id: gripper-3
  position: [40.98, 62.09]
  heading: -2.26
  speed: 1.13
  turn_rate: 0.32
  capabilities: [grip]
  capacity: 1.87
  operating_cost: 1.11
  detection_range: 11.49
- id: allround-4
  position: [47.29, 4.89]
  heading: 0.31
  speed: 1.07
  turn_rate: 0.65
  capabilities: [push, grip, lift]
  capacity: 2.03
  operating_cost: 3.29
  detection_range: 6.69
- id: gripper-5
  position: [66.1, 15.19]
  heading: 0.18
  speed: 1.28
  turn_rate: 0.55
  capabilities: [grip]
  capacity: 1.53
  operating_cost: 0.98
  detection_range: 13.95
- id: gripper-6
  position: [16.97, 2.12]
  heading: -1.03
  speed: 1.45
  turn_rate: 0.68
  capabilities: [grip]
  capacity: 1.58
  operating_cost: 1.0
  detection_range: 10.72
- id: gripper-7
  position: [65.78, 39.43]
  heading: -2.29
  speed: 1.19
  turn_rate: 0.66
  capabilities: [grip]
  capacity: 1.12
  operating_cost: 0.9
  detection_range: 8.97
parts:
- id: p0
  position: [13.4, 71.08]
  radius: 1.35
  weight: 0.57
  effort: 0.97
  capability: grip
- id: p1
  position: [27.69, 5.45]
  radius: 0.6
  weight: 3.97
  effort: 1.49
  capability: lift
- id: p2
  position: [67.59, 81.58]
  radius: 1.63
  weight: 0.46
  effort: 1.5
  capability: lift
- id: p3
  position: [51.07, 79.29]
  radius: 1.57
  weight: 2.3
  effort: 1.29
  capability: push
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
