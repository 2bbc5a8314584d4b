name: test50e-47
description: 'generated: graph none, 10 robots, 4 parts, 3 obstacles, 3 moving'
goal:
  position: [39.05, 34.22]
  radius: 7.1
obstacles:
- id: u-base
  shape: rect
  min: [37.08, 57.4]
  max: [54.38, 58.9]
- id: u-left
  shape: rect
  min: [35.58, 58.9]
  max: [37.08, 77.7]
- id: u-right
  shape: rect
  min: [54.38, 58.9]
  max: [55.88, 77.7]
dynamic_obstacles:
- id: d0
  position: [7.28, 87.98]
  radius: 1.29
  speed: 0.3
  heading: -0.26
  motion: random_walk
- id: d1
  position: [58.83, 36.92]
  radius: 1.5
  speed: 0.29
  heading: 3.05
  motion: random_walk
- id: d2
  position: [35.7, 89.5]
  radius: 1.47
  speed: 0.56
  heading: -1.52
  motion: random_walk
robots:
- id: gripper-0
  position: [72.62, 2.07]
  heading: -1.42
  speed: 1.39
  turn_rate: 0.78
  capabilities: [grip]
  capacity: 1.96
  operating_cost: 1.13
  detection_range: 13.32
- id: pusher-1
  position: [6.92, 15.55]
  heading: -0.79
  speed: 0.94
  turn_rate: 0.45
  capabilities: [push]
  capacity: 3.69
  operating_cost: 0.89
  detection_range: 11.95
- id: allround-2
  position: [14.25, 85.39]
  heading: 2.48
  speed: 0.92
  turn_rate: 0.61
  capabilities: [push, grip, lift]
  capacity: 2.84
  operating_cost: 3.26
  detection_range: 8.76
- id: lifter-3
  position: [65.8, 66.3]
  heading: -2.44
  speed: 0.91
  turn_rate: 0.57
  capabilities: [lift, push]
  capacity: 5.54
  operating_cost: 2.31
  detection_range: 9.96
- id: gripper-4
  position: [72.96, 93.42]
  heading: -0.84
  speed: 1.09
  turn_rate: 0.73
  capabilities: [grip]
  capacity: 1.88
  operating_cost: 0.95
  detection_range: 9.15
- id: pusher-5
  position: [34.81, 54.48]
  heading: 0.91
  speed: 0.85
  turn_rate: 0.68
  capabilities: [push]
  capacity: 3.88
  operating_cost: 0.95
  detection_range: 10.8
- id: gripper-6
  position: [50.94, 4.97]
  heading: 1.26
  speed: 1.12
  turn_rate: 0.43
  capabilities: [grip]
  capacity: 1.02
  operating_cost: 1.14
  detection_range: 11.91
- id: allround-7
  position: [53.3, 92.52]
  heading: 2.1
  speed: 1.03
  turn_rate: 0.64
  capabilities: [push, grip, lift]
  capacity: 2.62
  operating_cost: 2.78
  detection_range: 6.37
- id: lifter-8
  position: [24.75, 29.58]
  heading: -1.48
  speed: 0.71
  turn_rate: 0.58
  capabilities: [lift, push]
  capacity: 4.12
  operating_cost: 1.98
  detection_range: 6.1
- id: allround-9
  position: [62.25, 58.95]
  heading: -2.97
  speed: 1.12
  turn_rate: 0.54
  capabilities: [push, grip, lift]
  capacity: 2.27
  operating_cost: 2.72
  detection_range: 12.43
parts:
- id: p0
  position: [81.55, 83.41]
  radius: 0.7
  weight: 6.45
  effort: 1.72
  capability: push
- id: p1
  position: [90.18, 40.48]
  radius: 0.74
  weight: 1.89
  effort: 5.84
  capability: push
- id: p2
  position: [12.75, 64.05]
  radius: 1.44
  weight: 1.44
  effort: 0.52
  capability: grip
- id: p3
  position: [47.93, 62.88]
  radius: 1.68
  weight: 5.01
  effort: 1.69
  capability: lift
