name: paper50-41
description: 'generated: graph none, 8 robots, 10 parts, 6 obstacles, 3 moving'
goal:
  position: [65.1, 69.69]
  radius: 5.41
obstacles:
- id: b0
  shape: rect
  min: [74.65, 48.33]
  max: [79.97, 61.3]
- id: c1
  shape: circle
  position: [38.03, 7.91]
  radius: 3.69
- id: b2
  shape: rect
  min: [27.62, 12.63]
  max: [35.35, 23.7]
- id: b3
  shape: rect
  min: [28.2, 43.72]
  max: [30.6, 51.79]
- id: c4
  shape: circle
  position: [6.09, 68.66]
  radius: 4.3
- id: b5
  shape: rect
  min: [16.72, 17.16]
  max: [30.11, 23.46]
dynamic_obstacles:
- id: d0
  position: [39.68, 37.56]
  radius: 1.96
  speed: 0.77
  heading: 1.36
  motion: random_walk
- id: d1
  position: [87.11, 79.37]
  radius: 2.29
  speed: 0.58
  heading: -2.99
- id: d2
  position: [66.06, 63.94]
  radius: 1.74
  speed: 0.38
  heading: -2.3
  motion: random_walk
robots:
- id: pusher-0
  position: [44.89, 16.1]
  heading: -1.16
  speed: 0.84
  turn_rate: 0.56
  capabilities: [push]
  capacity: 2.97
  operating_cost: 1.1
  detection_range: 12.28
- id: allround-1
  position: [45.02, 42.15]
  heading: -1.26
  speed: 1.06
  turn_rate: 0.75
  capabilities: [push, grip, lift]
  capacity: 2.6
  operating_cost: 2.83
  detection_range: 13.28
- id: lifter-2
  position: [80.16, 11.3]
  heading: -2.56
  speed: 0.97
  turn_rate: 0.41
  capabilities: [lift, push]
  capacity: 5.15
  operating_cost: 2.35
  detection_range: 10.45
- id: allround-3
  position: [16.03, 39.52]
  heading: -0.94
  speed: 0.83
  turn_rate: 0.68
  capabilities: [push, grip, lift]
  capacity: 2.87
  operating_cost: 3.53
  detection_range: 7.93
- id: gripper-4
  position: [7.1, 52.82]
  heading: -1.3
  speed: 1.06
  turn_rate: 0.68
  capabilities: [grip]
  capacity: 1.82
  operating_cost: 0.95
  detection_range: 7.59
- id: gripper-5
  position: [12.62, 64.21]
  heading: -2.72
  speed: 1.21
  turn_rate: 0.66
  capabilities: [grip]
  capacity: 1.02
  operating_cost: 0.8
  detection_range: 12.45
- id: lifter-6
  position: [23.4, 90.83]
  heading: -1.09
  speed: 0.96
  capabilities: [lift, push]
  capacity: 3.34
  operating_cost: 1.6
  detection_range: 12.95
- id: gripper-7
  position: [61.42, 25.68]
  heading: -0.36
  speed: 1.17
  turn_rate: 0.51
  capabilities: [grip]
  capacity: 1.22
  operating_cost: 0.89
  detection_range: 8.89
parts:
- id: p0
  position: [56.41, 18.9]
  radius: 1.9
  weight: 3.93
  effort: 1.49
  capability: push
- id: p1
  position: [44.22, 81.78]
  radius: 1.95
  weight: 4.98
  effort: 1.13
  capability: lift
- id: p2
  position: [73.34, 78.9]
  radius: 1.97
  weight: 2.54
  effort: 3.68
  capability: lift
- id: p3
  position: [50.95, 86.91]
  radius: 0.65
  weight: 5.71
  effort: 1.37
  capability: push
- id: p4
  position: [18.04, 72.77]
  radius: 1.78
  weight: 8.37
  effort: 1.27
  capability: push
- id: p5
  position: [59.61, 14.75]
  radius: 0.56
  weight: 1.52
  effort: 1.61
  capability: lift
- id: p6
  position: [37.35, 27.21]
  radius: 1.61
  weight: 0.43
  effort: 0.76
  capability: push
- id: p7
  position: [65.38, 15.89]
  radius: 0.78
  weight: 5.52
  effort: 1.89
  capability: lift
- id: p8
  position: [5.4, 26.5]
  radius: 1.66
  weight: 5.07
  effort: 0.73
  capability: push
- id: p9
  position: [95.22, 57.4]
  radius: 0.94
  weight: 0.84
  effort: 0.69
  capability: grip
