name: test50c-25
description: 'generated: graph chain, 6 robots, 5 parts, 9 obstacles, 2 moving'
goal:
  position: [43.25, 39.79]
  radius: 6.19
obstacles:
- id: b0
  shape: rect
  min: [45.62, 14.77]
  max: [53.77, 19.06]
- id: c1
  shape: circle
  position: [63.06, 67.09]
  radius: 2.11
- id: c2
  shape: circle
  position: [74.02, 94.11]
  radius: 2.31
- id: b3
  shape: rect
  min: [18.76, 75.72]
  max: [23.89, 82.21]
- id: b4
  shape: rect
  min: [46.71, 75.12]
  max: [52.73, 84.0]
- id: b6
  shape: rect
  min: [5.37, 20.61]
  max: [16.59, 28.6]
- id: c7
  shape: circle
  position: [75.92, 6.1]
  radius: 5.14
- id: b9
  shape: rect
  min: [27.35, 3.65]
  max: [40.74, 8.8]
- id: b10
  shape: rect
  min: [80.17, 9.53]
  max: [93.81, 20.31]
dynamic_obstacles:
- id: d0
  position: [72.16, 83.54]
  radius: 2.07
  speed: 0.79
  heading: 2.0
- id: d1
  position: [84.15, 96.08]
  radius: 1.5
  speed: 0.75
  heading: -0.71
  motion: random_walk
robots:
- id: allround-0
  position: [77.1, 80.57]
  heading: -2.5
  speed: 0.95
  turn_rate: 0.74
  capabilities: [push, grip, lift]
  capacity: 2.82
  operating_cost: 2.62
  detection_range: 13.24
- id: gripper-1
  position: [96.86, 92.9]
  heading: 2.15
  speed: 1.55
  turn_rate: 0.59
  capabilities: [grip]
  capacity: 1.84
  operating_cost: 0.84
  detection_range: 8.36
- id: lifter-2
  position: [72.46, 69.82]
  heading: 2.15
  speed: 0.88
  turn_rate: 0.34
  capabilities: [lift, push]
  capacity: 4.72
  operating_cost: 1.86
  detection_range: 9.49
- id: lifter-3
  position: [6.18, 56.42]
  heading: 0.44
  speed: 0.62
  turn_rate: 0.74
  capabilities: [lift, push]
  capacity: 4.91
  operating_cost: 2.09
  detection_range: 8.99
- id: pusher-4
  position: [67.41, 76.96]
  heading: 1.33
  speed: 0.94
  turn_rate: 0.68
  capabilities: [push]
  capacity: 2.55
  operating_cost: 1.02
  detection_range: 11.06
- id: lifter-5
  position: [12.68, 83.74]
  heading: 1.5
  speed: 0.98
  turn_rate: 0.3
  capabilities: [lift, push]
  capacity: 3.77
  operating_cost: 1.79
  detection_range: 11.82
parts:
- id: p0
  position: [49.31, 89.11]
  radius: 0.69
  weight: 6.48
  effort: 1.87
  capability: push
- id: p1
  position: [75.87, 30.19]
  radius: 0.85
  weight: 1.2
  effort: 1.45
  capability: push
- id: p2
  position: [43.12, 1.99]
  radius: 0.68
  weight: 1.44
  effort: 4.88
  capability: grip
- id: p3
  position: [47.69, 26.67]
  radius: 1.3
  weight: 8.41
  effort: 1.4
  capability: push
- id: p4
  position: [3.09, 10.11]
  radius: 1.45
  weight: 1.64
  effort: 1.4
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p3, p4]
