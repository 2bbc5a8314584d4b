name: test50c-27
description: 'generated: graph star, 10 robots, 7 parts, 7 obstacles, 1 moving'
goal:
  position: [59.39, 45.0]
  radius: 5.34
obstacles:
- id: c0
  shape: circle
  position: [26.02, 72.08]
  radius: 2.43
- id: b1
  shape: rect
  min: [64.94, 23.75]
  max: [73.63, 27.35]
- id: b2
  shape: rect
  min: [50.29, 67.94]
  max: [63.81, 72.24]
- id: b3
  shape: rect
  min: [81.99, 5.88]
  max: [88.53, 9.34]
- id: c4
  shape: circle
  position: [79.01, 16.57]
  radius: 5.91
- id: b6
  shape: rect
  min: [68.48, 47.22]
  max: [71.09, 52.83]
- id: b7
  shape: rect
  min: [39.67, 74.21]
  max: [53.16, 87.97]
dynamic_obstacles:
- id: d0
  position: [9.33, 80.98]
  radius: 1.35
  speed: 0.71
  heading: 0.38
  motion: random_walk
robots:
- id: gripper-0
  position: [8.39, 6.54]
  heading: 0.63
  speed: 1.42
  turn_rate: 0.69
  capabilities: [grip]
  capacity: 1.96
  operating_cost: 1.17
  detection_range: 13.95
- id: gripper-1
  position: [75.09, 86.42]
  heading: -1.57
  speed: 1.18
  turn_rate: 0.72
  capabilities: [grip]
  capacity: 1.3
  operating_cost: 1.01
  detection_range: 6.5
- id: lifter-2
  position: [36.63, 53.13]
  heading: -2.15
  speed: 0.72
  turn_rate: 0.57
  capabilities: [lift, push]
  capacity: 3.37
  operating_cost: 2.29
  detection_range: 12.26
- id: gripper-3
  position: [59.46, 62.56]
  heading: 1.53
  speed: 1.54
  turn_rate: 0.52
  capabilities: [grip]
  capacity: 1.96
  operating_cost: 1.09
  detection_range: 12.95
- id: allround-4
  position: [41.92, 12.47]
  heading: 2.99
  speed: 1.06
  turn_rate: 0.4
  capabilities: [push, grip, lift]
  capacity: 2.81
  operating_cost: 3.24
  detection_range: 6.02
- id: gripper-5
  position: [67.03, 40.92]
  heading: -0.31
  speed: 1.44
  turn_rate: 0.38
  capabilities: [grip]
  capacity: 1.42
  operating_cost: 0.91
  detection_range: 11.35
- id: gripper-6
  position: [54.57, 21.4]
  heading: 1.56
  speed: 1.29
  turn_rate: 0.65
  capabilities: [grip]
  capacity: 1.9
  operating_cost: 1.03
  detection_range: 7.57
- id: pusher-7
  position: [4.95, 14.64]
  heading: -2.74
  speed: 1.07
  capabilities: [push]
  capacity: 3.1
  operating_cost: 0.9
  detection_range: 12.68
- id: pusher-8
  position: [33.48, 59.75]
  heading: -3.1
  speed: 0.81
  turn_rate: 0.32
  capabilities: [push]
  capacity: 3.92
  operating_cost: 0.8
  detection_range: 13.55
- id: lifter-9
  position: [22.48, 88.78]
  heading: -1.58
  speed: 0.71
  turn_rate: 0.7
  capabilities: [lift, push]
  capacity: 4.68
  operating_cost: 1.67
  detection_range: 13.68
parts:
- id: p0
  position: [46.6, 43.92]
  radius: 0.67
  weight: 0.8
  effort: 0.61
  capability: push
- id: p1
  position: [43.04, 56.59]
  radius: 1.36
  weight: 2.86
  effort: 1.04
  capability: push
- id: p2
  position: [10.28, 50.57]
  radius: 1.21
  weight: 4.09
  effort: 1.62
  capability: push
- id: p3
  position: [71.09, 85.38]
  radius: 0.56
  weight: 1.86
  effort: 0.56
  capability: lift
- id: p4
  position: [95.52, 77.15]
  radius: 0.83
  weight: 0.73
  effort: 1.17
  capability: push
- id: p5
  position: [36.26, 31.64]
  radius: 0.56
  weight: 3.31
  effort: 1.55
  capability: grip
- id: p6
  position: [30.7, 97.67]
  radius: 1.04
  weight: 0.69
  effort: 1.66
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
