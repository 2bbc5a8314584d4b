name: test50e-05
description: 'generated: graph none, 7 robots, 5 parts, 7 obstacles, 1 moving'
goal:
  position: [40.47, 45.24]
  radius: 7.58
obstacles:
- id: b0
  shape: rect
  min: [11.66, 8.13]
  max: [16.34, 15.49]
- id: c1
  shape: circle
  position: [78.61, 57.67]
  radius: 5.43
- id: c2
  shape: circle
  position: [83.15, 13.77]
  radius: 4.95
- id: c3
  shape: circle
  position: [6.07, 55.12]
  radius: 3.08
- id: b4
  shape: rect
  min: [74.1, 24.08]
  max: [83.08, 35.56]
- id: c5
  shape: circle
  position: [13.08, 36.12]
  radius: 5.71
- id: b6
  shape: rect
  min: [76.12, 5.17]
  max: [83.75, 7.84]
dynamic_obstacles:
- id: d0
  position: [38.86, 70.65]
  radius: 1.36
  speed: 0.21
  heading: -2.81
  motion: random_walk
robots:
- id: pusher-0
  position: [32.8, 11.76]
  heading: 0.53
  speed: 0.85
  turn_rate: 0.74
  capabilities: [push]
  capacity: 3.22
  operating_cost: 1.13
  detection_range: 10.77
- id: gripper-1
  position: [41.1, 49.01]
  heading: 1.55
  speed: 1.04
  turn_rate: 0.52
  capabilities: [grip]
  capacity: 1.1
  operating_cost: 0.91
  detection_range: 11.23
- id: lifter-2
  position: [60.99, 34.18]
  heading: -3.08
  speed: 0.83
  turn_rate: 0.36
  capabilities: [lift, push]
  capacity: 3.07
  operating_cost: 1.78
  detection_range: 6.95
- id: lifter-3
  position: [96.01, 62.43]
  heading: 1.83
  speed: 0.63
  turn_rate: 0.51
  capabilities: [lift, push]
  capacity: 5.12
  operating_cost: 1.91
  detection_range: 10.1
- id: pusher-4
  position: [79.37, 82.8]
  heading: -1.54
  speed: 1.28
  turn_rate: 0.78
  capabilities: [push]
  capacity: 3.94
  operating_cost: 1.14
  detection_range: 13.14
- id: lifter-5
  position: [72.08, 50.29]
  heading: 2.71
  speed: 0.97
  turn_rate: 0.44
  capabilities: [lift, push]
  capacity: 4.26
  operating_cost: 1.88
  detection_range: 10.95
- id: allround-6
  position: [51.63, 60.88]
  heading: 0.06
  speed: 0.84
  turn_rate: 0.51
  capabilities: [push, grip, lift]
  capacity: 2.16
  operating_cost: 2.63
  detection_range: 7.22
parts:
- id: p0
  position: [40.0, 76.06]
  radius: 1.47
  weight: 4.0
  effort: 1.97
  capability: push
- id: p1
  position: [34.73, 58.04]
  radius: 1.85
  weight: 4.08
  effort: 1.44
  capability: push
- id: p2
  position: [19.8, 43.94]
  radius: 1.55
  weight: 0.57
  effort: 1.16
  capability: grip
- id: p3
  position: [93.56, 42.92]
  radius: 0.78
  weight: 1.75
  effort: 1.98
  capability: grip
- id: p4
  position: [15.8, 79.7]
  radius: 1.28
  weight: 2.51
  effort: 0.89
  capability: push
