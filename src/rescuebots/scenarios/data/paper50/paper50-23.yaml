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
  position: [71.63, 49.86]
  radius: 2.08
  speed: 0.57
  heading: 1.34
- id: d1
  position: [40.83, 78.57]
  radius: 1.03
  speed: 0.68
  heading: 1.17
  motion: random_walk
- id: d2
  position: [96.98, 29.71]
  radius: 1.94
  speed: 0.73
  heading: -2.18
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
  position: [29.73, 27.91]
  radius: 1.55
  weight: 1.77
  effort: 1.33
  capability: grip
- id: p1
  position: [23.96, 42.03]
  radius: 0.64
  weight: 0.92
  effort: 1.23
  capability: grip
- id: p2
  position: [56.51, 16.8]
  radius: 0.65
  weight: 0.36
  effort: 0.69
  capability: lift
- id: p3
  position: [86.13, 7.54]
  radius: 1.14
  weight: 3.44
  effort: 0.62
  capability: push
- id: p4
  position: [83.69, 39.36]
  radius: 1.2
  weight: 1.75
  effort: 1.63
  capability: grip
- id: p5
  position: [2.72, 71.33]
  radius: 0.87
  weight: 0.86
  effort: 1.21
  capability: grip
- id: p6
  position: [2.99, 74.76]
  radius: 1.39
  weight: 2.11
  effort: 1.21
  capability: lift
- id: p7
  position: [85.69, 52.67]
  radius: 1.69
  weight: 0.87
  effort: 1.92
  capability: grip
- id: p8
  position: [54.34, 70.48]
  radius: 1.18
  weight: 0.43
  effort: 1.08
  capability: grip
- id: p9
  position: [47.63, 43.21]
  radius: 0.69
  weight: 1.77
  effort: 1.77
  capability: grip
- id: p10
  position: [26.13, 53.84]
  radius: 0.51
  weight: 1.4
  effort: 1.03
  capability: lift
- id: p11
  position: [75.78, 75.8]
  radius: 1.53
  weight: 0.75
  effort: 1.74
  capability: lift
