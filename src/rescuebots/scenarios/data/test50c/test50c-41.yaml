name: test50c-41
description: 'generated: graph none, 4 robots, 6 parts, 5 obstacles, 1 moving'
goal:
  position: [55.89, 34.83]
  radius: 7.71
obstacles:
- id: c0
  shape: circle
  position: [93.51, 90.45]
  radius: 5.43
- id: b1
  shape: rect
  min: [19.81, 18.12]
  max: [31.92, 21.41]
- id: c2
  shape: circle
  position: [91.44, 85.66]
  radius: 4.1
- id: c3
  shape: circle
  position: [31.64, 32.43]
  radius: 2.69
- id: b5
  shape: rect
  min: [62.14, 92.83]
  max: [64.39, 94.95]
dynamic_obstacles:
- id: d0
  position: [45.73, 52.93]
  radius: 1.6
  speed: 0.41
  heading: -0.55
  motion: random_walk
robots:
- id: allround-0
  position: [74.62, 72.51]
  heading: 0.46
  speed: 0.94
  turn_rate: 0.37
  capabilities: [push, grip, lift]
  capacity: 2.33
  operating_cost: 2.93
  detection_range: 9.31
- id: lifter-1
  position: [31.35, 8.61]
  heading: -1.87
  speed: 0.87
  turn_rate: 0.79
  capabilities: [lift, push]
  capacity: 3.6
  operating_cost: 2.02
  detection_range: 11.91
- id: gripper-2
  position: [49.97, 77.72]
  heading: -2.63
  speed: 1.23
  capabilities: [grip]
  capacity: 1.96
  operating_cost: 0.98
  detection_range: 8.5
- id: pusher-3
  position: [12.53, 82.97]
  heading: 2.2
  speed: 0.8
  turn_rate: 0.73
  capabilities: [push]
  capacity: 2.02
  operating_cost: 0.87
  detection_range: 9.09
parts:
- id: p0
  position: [64.84, 64.02]
  radius: 0.9
  weight: 1.04
  effort: 0.59
  capability: grip
- id: p1
  position: [5.56, 20.91]
  radius: 1.69
  weight: 4.07
  effort: 1.94
  capability: lift
- id: p2
  position: [73.6, 38.75]
  radius: 1.62
  weight: 4.21
  effort: 1.59
  capability: grip
- id: p3
  position: [33.65, 95.84]
  radius: 1.74
  weight: 2.79
  effort: 0.64
  capability: grip
- id: p4
  position: [18.46, 31.52]
  radius: 1.17
  weight: 0.89
  effort: 1.11
  capability: grip
- id: p5
  position: [77.76, 10.57]
  radius: 1.13
  weight: 0.83
  effort: 1.97
  capability: grip
