name: test50c-17
description: 'generated: graph none, 9 robots, 6 parts, 3 obstacles, 3 moving'
goal:
  position: [45.69, 67.52]
  radius: 6.81
obstacles:
- id: c0
  shape: circle
  position: [82.4, 33.32]
  radius: 3.81
- id: b1
  shape: rect
  min: [11.87, 77.33]
  max: [20.63, 87.96]
- id: c2
  shape: circle
  position: [75.72, 26.82]
  radius: 2.44
dynamic_obstacles:
- id: d0
  position: [40.83, 66.37]
  radius: 1.17
  speed: 0.27
  heading: -0.29
- id: d1
  position: [80.25, 80.88]
  radius: 2.36
  speed: 0.39
  heading: 3.14
  motion: random_walk
- id: d2
  position: [54.58, 25.39]
  radius: 1.3
  speed: 0.77
  heading: -2.05
robots:
- id: lifter-0
  position: [74.08, 54.03]
  heading: 0.63
  speed: 0.65
  turn_rate: 0.47
  capabilities: [lift, push]
  capacity: 3.97
  operating_cost: 2.06
  detection_range: 6.34
- id: pusher-1
  position: [23.63, 61.73]
  heading: -2.42
  speed: 0.87
  turn_rate: 0.71
  capabilities: [push]
  capacity: 2.16
  operating_cost: 0.92
  detection_range: 6.74
- id: lifter-2
  position: [16.61, 66.26]
  heading: 0.43
  speed: 0.9
  turn_rate: 0.41
  capabilities: [lift, push]
  capacity: 3.78
  operating_cost: 1.67
  detection_range: 11.95
- id: pusher-3
  position: [96.45, 17.23]
  heading: -3.11
  speed: 0.85
  turn_rate: 0.34
  capabilities: [push]
  capacity: 3.68
  operating_cost: 1.04
  detection_range: 11.62
- id: lifter-4
  position: [96.75, 46.89]
  heading: -0.56
  speed: 0.93
  turn_rate: 0.54
  capabilities: [lift, push]
  capacity: 5.1
  operating_cost: 2.3
  detection_range: 9.49
- id: allround-5
  position: [59.3, 76.08]
  heading: 2.28
  speed: 0.87
  turn_rate: 0.37
  capabilities: [push, grip, lift]
  capacity: 2.45
  operating_cost: 2.93
  detection_range: 10.09
- id: lifter-6
  position: [61.0, 22.3]
  heading: -1.79
  speed: 0.89
  turn_rate: 0.43
  capabilities: [lift, push]
  capacity: 3.81
  operating_cost: 1.98
  detection_range: 11.28
- id: gripper-7
  position: [8.79, 15.35]
  heading: -1.32
  speed: 1.38
  turn_rate: 0.43
  capabilities: [grip]
  capacity: 1.37
  operating_cost: 1.16
  detection_range: 6.9
- id: pusher-8
  position: [15.23, 41.9]
  heading: 0.1
  speed: 1.25
  turn_rate: 0.75
  capabilities: [push]
  capacity: 3.72
  operating_cost: 1.08
  detection_range: 11.68
parts:
- id: p0
  position: [54.79, 46.8]
  radius: 1.19
  weight: 3.76
  effort: 1.62
  capability: grip
- id: p1
  position: [27.88, 24.95]
  radius: 1.17
  weight: 5.98
  effort: 1.8
  capability: lift
- id: p2
  position: [64.0, 39.85]
  radius: 1.98
  weight: 0.96
  effort: 1.46
  capability: push
- id: p3
  position: [80.55, 47.54]
  radius: 1.83
  weight: 7.16
  effort: 1.58
  capability: push
- id: p4
  position: [81.48, 20.54]
  radius: 1.94
  weight: 2.06
  effort: 1.68
  capability: lift
- id: p5
  position: [51.55, 36.81]
  radius: 1.36
  weight: 1.2
  effort: 1.16
  capability: grip
