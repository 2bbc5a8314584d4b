name: paper50-23
description: 'generated: graph none, 3 robots, 12 parts, 11 obstacles, 3 moving'
goal:
  position: [62.09, 59.55]
  radius: 5.74
obstacles:
- id: u-base
  shape: rect
  min: [21.11, 33.52]
  max: [38.53, 35.02]
- id: u-left
  shape: rect
  min: [19.61, 16.1]
  max: [21.11, 35.02]
- id: u-right
  shape: rect
  min: [38.53, 16.1]
  max: [40.03, 35.02]
- id: c0
  shape: circle
  position: [72.08, 3.39]
  radius: 2.74
- id: c1
  shape: circle
  position: [47.63, 85.33]
  radius: 5.88
- id: b2
  shape: rect
  min: [71.04, 30.36]
  max: [78.31, 40.85]
- id: c3
  shape: circle
  position: [39.6, 47.79]
  radius: 3.31
- id: c4
  shape: circle
  position: [34.08, 86.89]
  radius: 2.99
- id: c5
  shape: circle
  position: [74.95, 94.45]
  radius: 2.99
- id: b7
  shape: rect
  min: [10.59, 41.84]
  max: [15.14, 55.5]
- id: c8
  shape: circle
  position: [65.65, 86.66]
  radius: 3.37
dynamic_obstacles:
- id: d0
  position: [19.22, 91.68]
  radius: 2.4
  speed: 0.4
  heading: -1.83
  motion: random_walk
- id: d1
  position: [64.23, 35.66]
  radius: 2.05
  speed: 0.47
  heading: 2.47
  motion: random_walk
- id: d2
  position: [51.14, 35.92]
  radius: 1.43
  speed: 0.74
  heading: -1.26
  motion: random_walk
robots:
- id: lifter-0
  position: [33.28, 19.35]
  heading: -2.92
  speed: 0.97
  turn_rate: 0.66
  capabilities: [lift, push]
  capacity: 3.45
  operating_cost: 1.69
  detection_range: 6.4
- id: pusher-1
  position: [43.42, 24.6]
  heading: 0.01
  speed: 0.93
  turn_rate: 0.37
  capabilities: [push]
  capacity: 3.09
  operating_cost: 1.15
  detection_range: 13.63
- id: gripper-2
  position: [92.51, 77.27]
  heading: 0.64
  speed: 1.45
  turn_rate: 0.51
  capabilities: [grip]
  capacity: 1.86
  operating_cost: 0.85
  detection_range: 11.11
parts:
- id: p0
  position: [74.68, 85.8]
  radius: 1.54
  weight: 1.77
  effort: 1.33
  capability: grip
- id: p1
  position: [70.71, 47.63]
  radius: 0.65
  weight: 1.84
  effort: 5.04
  capability: lift
- id: p2
  position: [53.83, 76.27]
  radius: 0.62
  weight: 0.82
  effort: 1.03
  capability: grip
- id: p3
  position: [76.07, 71.19]
  radius: 1.04
  weight: 2.68
  effort: 1.2
  capability: push
- id: p4
  position: [72.03, 49.86]
  radius: 1.21
  weight: 1.04
  effort: 0.87
  capability: grip
- id: p5
  position: [47.57, 3.58]
  radius: 0.62
  weight: 1.44
  effort: 1.92
  capability: push
- id: p6
  position: [41.0, 78.04]
  radius: 1.92
  weight: 0.91
  effort: 1.18
  capability: grip
- id: p7
  position: [78.79, 67.93]
  radius: 0.72
  weight: 4.59
  effort: 2.72
  capability: push
- id: p8
  position: [98.36, 29.12]
  radius: 0.56
  weight: 2.9
  effort: 1.53
  capability: lift
- id: p9
  position: [86.8, 16.88]
  radius: 1.35
  weight: 1.14
  effort: 0.85
  capability: lift
- id: p10
  position: [3.98, 53.21]
  radius: 1.74
  weight: 6.17
  effort: 0.58
  capability: push
- id: p11
  position: [45.17, 23.87]
  radius: 0.51
  weight: 1.52
  effort: 0.51
  capability: lift
