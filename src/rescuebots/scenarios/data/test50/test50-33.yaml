name: test50-33
description: 'generated: graph star, 10 robots, 5 parts, 5 obstacles, 1 moving'
goal:
  position: [37.41, 30.39]
  radius: 6.35
obstacles:
- id: u-base
  shape: rect
  min: [60.57, 31.28]
  max: [79.55, 32.78]
- id: u-left
  shape: rect
  min: [59.07, 32.78]
  max: [60.57, 53.26]
- id: u-right
  shape: rect
  min: [79.55, 32.78]
  max: [81.05, 53.26]
- id: b0
  shape: rect
  min: [32.6, 45.58]
  max: [37.04, 51.88]
- id: c1
  shape: circle
  position: [78.21, 9.97]
  radius: 3.88
dynamic_obstacles:
- id: d0
  position: [32.16, 67.97]
  radius: 1.11
  speed: 0.77
  heading: -1.79
robots:
- id: allround-0
  position: [14.03, 11.09]
  heading: 0.01
  speed: 0.96
  turn_rate: 0.58
  capabilities: [push, grip, lift]
  capacity: 2.27
  operating_cost: 3.17
  detection_range: 8.52
- id: gripper-1
  position: [35.77, 74.95]
  heading: 2.63
  speed: 1.27
  turn_rate: 0.39
  capabilities: [grip]
  capacity: 1.32
  operating_cost: 0.86
  detection_range: 11.04
- id: pusher-2
  position: [15.27, 59.2]
  heading: 2.45
  speed: 1.23
  turn_rate: 0.67
  capabilities: [push]
  capacity: 3.33
  operating_cost: 0.98
  detection_range: 10.9
- id: lifter-3
  position: [41.64, 95.62]
  heading: 1.97
  speed: 0.93
  turn_rate: 0.61
  capabilities: [lift, push]
  capacity: 5.75
  operating_cost: 1.72
  detection_range: 10.46
- id: lifter-4
  position: [89.91, 58.43]
  heading: 0.35
  speed: 0.97
  turn_rate: 0.78
  capabilities: [lift, push]
  capacity: 4.81
  operating_cost: 2.24
  detection_range: 11.92
- id: pusher-5
  position: [21.08, 5.95]
  heading: -1.67
  speed: 1.12
  turn_rate: 0.66
  capabilities: [push]
  capacity: 2.82
  operating_cost: 1.0
  detection_range: 7.34
- id: pusher-6
  position: [64.98, 73.48]
  heading: -0.86
  speed: 1.13
  turn_rate: 0.67
  capabilities: [push]
  capacity: 3.39
  operating_cost: 1.07
  detection_range: 13.97
- id: lifter-7
  position: [49.31, 22.47]
  heading: 2.62
  speed: 0.99
  turn_rate: 0.46
  capabilities: [lift, push]
  capacity: 3.64
  operating_cost: 1.81
  detection_range: 12.12
- id: allround-8
  position: [2.56, 39.26]
  heading: 2.17
  speed: 0.91
  turn_rate: 0.48
  capabilities: [push, grip, lift]
  capacity: 3.11
  operating_cost: 2.53
  detection_range: 12.53
- id: pusher-9
  position: [64.27, 68.86]
  heading: 2.16
  speed: 1.06
  turn_rate: 0.3
  capabilities: [push]
  capacity: 3.51
  operating_cost: 0.93
  detection_range: 12.6
parts:
- id: p0
  position: [96.13, 55.37]
  radius: 1.57
  weight: 2.58
  effort: 0.74
  capability: push
- id: p1
  position: [12.8, 6.43]
  radius: 1.74
  weight: 3.34
  effort: 1.51
  capability: grip
- id: p2
  position: [92.0, 44.82]
  radius: 1.3
  weight: 3.75
  effort: 3.21
  capability: lift
- id: p3
  position: [66.91, 74.81]
  radius: 1.03
  weight: 1.2
  effort: 1.22
  capability: push
- id: p4
  position: [53.63, 5.19]
  radius: 0.87
  weight: 5.64
  effort: 0.58
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
