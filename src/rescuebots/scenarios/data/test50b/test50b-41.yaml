name: test50b-41
description: 'generated: graph none, 4 robots, 9 parts, 8 obstacles, 1 moving'
goal:
  position: [46.24, 38.66]
  radius: 5.84
obstacles:
- id: u-base
  shape: rect
  min: [15.3, 68.47]
  max: [35.38, 69.97]
- id: u-left
  shape: rect
  min: [13.8, 69.97]
  max: [15.3, 91.55]
- id: u-right
  shape: rect
  min: [35.38, 69.97]
  max: [36.88, 91.55]
- id: b0
  shape: rect
  min: [80.57, 0.54]
  max: [84.59, 4.21]
- id: b1
  shape: rect
  min: [29.24, 71.99]
  max: [32.87, 84.0]
- id: c2
  shape: circle
  position: [96.88, 68.63]
  radius: 2.57
- id: b3
  shape: rect
  min: [66.57, 30.09]
  max: [75.41, 33.43]
- id: c4
  shape: circle
  position: [89.58, 96.24]
  radius: 2.59
dynamic_obstacles:
- id: d0
  position: [89.26, 81.65]
  radius: 1.01
  speed: 0.32
  heading: 1.48
  motion: random_walk
robots:
- id: lifter-0
  position: [73.41, 49.17]
  heading: 3.03
  speed: 0.65
  turn_rate: 0.36
  capabilities: [lift, push]
  capacity: 3.75
  operating_cost: 2.36
  detection_range: 8.14
- id: allround-1
  position: [23.04, 91.1]
  heading: -3.09
  speed: 1.19
  turn_rate: 0.36
  capabilities: [push, grip, lift]
  capacity: 2.34
  operating_cost: 3.52
  detection_range: 9.05
- id: gripper-2
  position: [29.96, 60.7]
  heading: 2.51
  speed: 1.59
  turn_rate: 0.62
  capabilities: [grip]
  capacity: 1.15
  operating_cost: 1.05
  detection_range: 8.43
- id: pusher-3
  position: [25.48, 94.42]
  heading: 0.67
  speed: 1.21
  capabilities: [push]
  capacity: 3.67
  operating_cost: 0.88
  detection_range: 12.59
parts:
- id: p0
  position: [67.13, 62.78]
  radius: 0.76
  weight: 1.29
  effort: 1.28
  capability: lift
- id: p1
  position: [14.83, 30.74]
  radius: 1.6
  weight: 1.41
  effort: 4.86
  capability: grip
- id: p2
  position: [28.32, 54.69]
  radius: 1.27
  weight: 2.13
  effort: 0.58
  capability: grip
- id: p3
  position: [3.89, 73.55]
  radius: 0.65
  weight: 0.58
  effort: 1.4
  capability: push
- id: p4
  position: [31.23, 52.62]
  radius: 1.67
  weight: 0.8
  effort: 5.95
  capability: grip
- id: p5
  position: [43.95, 62.73]
  radius: 0.55
  weight: 0.7
  effort: 8.08
  capability: grip
- id: p6
  position: [36.6, 61.65]
  radius: 1.62
  weight: 3.71
  effort: 1.58
  capability: lift
- id: p7
  position: [35.64, 7.26]
  radius: 1.22
  weight: 0.96
  effort: 1.84
  capability: lift
- id: p8
  position: [68.73, 70.97]
  radius: 0.8
  weight: 4.37
  effort: 0.51
  capability: push
