name: test50d-20
description: 'generated: graph tree, 5 robots, 12 parts, 6 obstacles, 1 moving'
goal:
  position: [64.09, 51.44]
  radius: 7.63
obstacles:
- id: b0
  shape: rect
  min: [58.9, 88.29]
  max: [63.83, 92.33]
- id: b1
  shape: rect
  min: [42.2, 77.14]
  max: [54.1, 88.46]
- id: b2
  shape: rect
  min: [77.83, 46.93]
  max: [88.1, 60.49]
- id: c3
  shape: circle
  position: [86.79, 70.24]
  radius: 2.37
- id: c4
  shape: circle
  position: [34.99, 56.78]
  radius: 3.59
- id: c5
  shape: circle
  position: [20.74, 19.17]
  radius: 5.86
dynamic_obstacles:
- id: d0
  position: [25.48, 36.63]
  radius: 1.37
  speed: 0.45
  heading: -0.78
  motion: random_walk
robots:
- id: lifter-0
  position: [61.28, 62.0]
  heading: 2.53
  speed: 0.9
  capabilities: [lift, push]
  capacity: 3.55
  operating_cost: 2.29
  detection_range: 8.99
- id: pusher-1
  position: [34.23, 77.46]
  heading: 1.71
  speed: 1.26
  turn_rate: 0.74
  capabilities: [push]
  capacity: 3.75
  operating_cost: 1.11
  detection_range: 9.96
- id: gripper-2
  position: [24.29, 71.96]
  heading: 0.08
  speed: 1.52
  turn_rate: 0.52
  capabilities: [grip]
  capacity: 1.59
  operating_cost: 1.01
  detection_range: 8.65
- id: allround-3
  position: [1.69, 44.33]
  heading: -1.88
  speed: 0.94
  turn_rate: 0.65
  capabilities: [push, grip, lift]
  capacity: 3.48
  operating_cost: 3.21
  detection_range: 12.99
- id: gripper-4
  position: [96.51, 26.94]
  heading: -0.92
  speed: 1.28
  turn_rate: 0.79
  capabilities: [grip]
  capacity: 1.05
  operating_cost: 0.92
  detection_range: 6.44
parts:
- id: p0
  position: [37.77, 20.81]
  radius: 1.87
  weight: 1.56
  effort: 7.42
  capability: lift
- id: p1
  position: [94.96, 82.02]
  radius: 1.74
  weight: 1.79
  effort: 7.34
  capability: push
- id: p2
  position: [64.42, 31.31]
  radius: 1.65
  weight: 3.27
  effort: 1.66
  capability: grip
- id: p3
  position: [65.21, 66.12]
  radius: 2.0
  weight: 1.59
  effort: 1.41
  capability: grip
- id: p4
  position: [32.14, 14.58]
  radius: 1.36
  weight: 0.84
  effort: 6.31
  capability: grip
- id: p5
  position: [72.02, 69.25]
  radius: 1.35
  weight: 1.45
  effort: 1.02
  capability: lift
- id: p6
  position: [76.47, 78.98]
  radius: 0.89
  weight: 0.32
  effort: 0.9
  capability: push
- id: p7
  position: [7.81, 5.05]
  radius: 1.09
  weight: 5.5
  effort: 1.33
  capability: push
- id: p8
  position: [96.66, 3.8]
  radius: 1.15
  weight: 4.34
  effort: 1.51
  capability: lift
- id: p9
  position: [38.4, 6.17]
  radius: 0.55
  weight: 2.34
  effort: 1.37
  capability: push
- id: p10
  position: [45.64, 40.83]
  radius: 1.53
  weight: 3.37
  effort: 1.12
  capability: push
- id: p11
  position: [51.15, 27.32]
  radius: 0.62
  weight: 2.01
  effort: 0.7
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p1, p3]
- [p1, p4]
- [p2, p5]
- [p3, p6]
- [p2, p7]
- [p5, p8]
- [p7, p9]
- [p0, p10]
- [p10, p11]
