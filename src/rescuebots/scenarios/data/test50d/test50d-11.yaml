name: test50d-11
description: 'generated: graph none, 10 robots, 12 parts, 1 obstacles, 3 moving'
goal:
  position: [61.09, 57.78]
  radius: 7.8
obstacles:
- id: b0
  shape: rect
  min: [17.74, 94.13]
  max: [30.08, 97.0]
dynamic_obstacles:
- id: d0
  position: [63.75, 50.83]
  radius: 1.55
  speed: 0.27
  heading: 1.29
- id: d1
  position: [80.08, 5.58]
  radius: 2.29
  speed: 0.57
  heading: -0.79
- id: d2
  position: [20.61, 88.81]
  radius: 1.37
  speed: 0.29
  heading: -2.82
  motion: random_walk
robots:
- id: allround-0
  position: [74.24, 10.27]
  heading: -2.96
  speed: 1.09
  turn_rate: 0.49
  capabilities: [push, grip, lift]
  capacity: 3.49
  operating_cost: 3.59
  detection_range: 11.85
- id: allround-1
  position: [95.27, 90.18]
  heading: -1.87
  speed: 0.87
  turn_rate: 0.72
  capabilities: [push, grip, lift]
  capacity: 3.13
  operating_cost: 2.82
  detection_range: 10.01
- id: gripper-2
  position: [11.81, 33.51]
  heading: -1.82
  speed: 1.4
  turn_rate: 0.58
  capabilities: [grip]
  capacity: 1.17
  operating_cost: 1.14
  detection_range: 10.04
- id: pusher-3
  position: [72.6, 5.02]
  heading: 0.9
  speed: 1.24
  turn_rate: 0.49
  capabilities: [push]
  capacity: 2.87
  operating_cost: 0.85
  detection_range: 12.64
- id: allround-4
  position: [3.42, 20.51]
  heading: -0.46
  speed: 1.05
  turn_rate: 0.64
  capabilities: [push, grip, lift]
  capacity: 3.42
  operating_cost: 3.27
- id: pusher-5
  position: [54.11, 59.1]
  heading: 0.73
  speed: 1.04
  turn_rate: 0.54
  capabilities: [push]
  capacity: 3.09
  operating_cost: 1.12
  detection_range: 11.44
- id: lifter-6
  position: [5.67, 51.91]
  heading: 1.92
  speed: 0.86
  turn_rate: 0.73
  capabilities: [lift, push]
  capacity: 4.64
  operating_cost: 1.78
  detection_range: 6.15
- id: allround-7
  position: [35.98, 8.96]
  heading: 0.99
  speed: 1.05
  turn_rate: 0.67
  capabilities: [push, grip, lift]
  capacity: 2.78
  operating_cost: 3.2
  detection_range: 11.72
- id: lifter-8
  position: [45.85, 32.91]
  heading: -0.45
  speed: 0.79
  turn_rate: 0.58
  capabilities: [lift, push]
  capacity: 4.79
  operating_cost: 2.24
  detection_range: 7.95
- id: gripper-9
  position: [28.03, 88.15]
  heading: -1.91
  speed: 1.05
  turn_rate: 0.41
  capabilities: [grip]
  capacity: 1.87
  operating_cost: 1.06
  detection_range: 8.58
parts:
- id: p0
  position: [44.45, 37.43]
  radius: 1.32
  weight: 6.14
  effort: 1.83
  capability: lift
- id: p1
  position: [36.74, 66.84]
  radius: 0.94
  weight: 2.78
  effort: 2.0
  capability: grip
- id: p2
  position: [12.49, 80.44]
  radius: 0.58
  weight: 4.72
  effort: 1.02
  capability: lift
- id: p3
  position: [82.4, 54.54]
  radius: 0.77
  weight: 4.66
  effort: 0.55
  capability: lift
- id: p4
  position: [71.97, 37.68]
  radius: 0.76
  weight: 2.57
  effort: 1.9
  capability: grip
- id: p5
  position: [33.96, 42.93]
  radius: 1.15
  weight: 3.42
  effort: 1.61
  capability: push
- id: p6
  position: [17.24, 2.6]
  radius: 0.82
  weight: 1.14
  effort: 1.82
  capability: push
- id: p7
  position: [76.36, 49.9]
  radius: 1.74
  weight: 2.82
  effort: 1.15
  capability: grip
- id: p8
  position: [75.78, 71.25]
  radius: 0.52
  weight: 2.97
  effort: 1.38
  capability: push
- id: p9
  position: [61.82, 84.62]
  radius: 1.9
  weight: 1.72
  effort: 1.05
  capability: lift
- id: p10
  position: [32.05, 21.98]
  radius: 1.11
  weight: 0.76
  effort: 0.64
  capability: lift
- id: p11
  position: [43.69, 85.86]
  radius: 1.46
  weight: 1.29
  effort: 0.92
  capability: grip
