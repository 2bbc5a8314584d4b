name: test50b-11
description: 'generated: graph none, 3 robots, 5 parts, 4 obstacles, 3 moving'
goal:
  position: [33.99, 43.02]
  radius: 7.75
obstacles:
- id: c0
  shape: circle
  position: [71.7, 49.75]
  radius: 5.16
- id: c1
  shape: circle
  position: [64.16, 31.05]
  radius: 4.74
- id: c2
  shape: circle
  position: [33.73, 11.7]
  radius: 5.48
- id: c3
  shape: circle
  position: [92.74, 60.2]
  radius: 3.35
dynamic_obstacles:
- id: d0
  position: [43.45, 7.91]
  radius: 1.83
  speed: 0.38
  heading: -2.1
  motion: random_walk
- id: d1
  position: [47.38, 90.06]
  radius: 1.54
  speed: 0.76
  heading: -1.04
- id: d2
  position: [77.6, 59.79]
  radius: 2.42
  speed: 0.36
  heading: 0.14
robots:
- id: pusher-0
  position: [35.91, 41.41]
  heading: -1.02
  speed: 1.02
  turn_rate: 0.4
  capabilities: [push]
  capacity: 2.71
  operating_cost: 1.2
  detection_range: 7.46
- id: gripper-1
  position: [10.71, 48.37]
  heading: 0.89
  speed: 1.4
  turn_rate: 0.44
  capabilities: [grip]
  capacity: 1.27
  operating_cost: 0.87
  detection_range: 12.64
- id: lifter-2
  position: [7.95, 64.02]
  heading: -1.67
  speed: 0.8
  turn_rate: 0.79
  capabilities: [lift, push]
  capacity: 4.97
  operating_cost: 2.23
  detection_range: 12.6
parts:
- id: p0
  position: [78.65, 38.28]
  radius: 1.85
  weight: 3.83
  effort: 0.71
  capability: push
- id: p1
  position: [95.84, 37.95]
  radius: 1.57
  weight: 3.84
  effort: 1.54
  capability: lift
- id: p2
  position: [18.15, 76.63]
  radius: 0.93
  weight: 4.69
  effort: 1.5
  capability: lift
- id: p3
  position: [84.73, 96.64]
  radius: 1.92
  weight: 0.51
  effort: 1.04
  capability: grip
- id: p4
  position: [78.69, 66.32]
  radius: 1.6
  weight: 4.27
  effort: 2.41
  capability: push
