name: paper50-02
description: 'generated: graph tree, 8 robots, 12 parts, 7 obstacles, 0 moving'
goal:
  position: [36.45, 48.76]
  radius: 7.86
obstacles:
- id: b0
  shape: rect
  min: [44.87, 78.92]
  max: [49.31, 90.37]
- id: b1
  shape: rect
  min: [72.66, 30.14]
  max: [76.42, 36.73]
- id: c2
  shape: circle
  position: [12.99, 51.04]
  radius: 5.04
- id: b3
  shape: rect
  min: [76.5, 56.02]
  max: [82.37, 65.94]
- id: c4
  shape: circle
  position: [18.94, 35.85]
  radius: 5.79
- id: b5
  shape: rect
  min: [91.87, 60.54]
  max: [98.62, 73.7]
- id: c6
  shape: circle
  position: [49.88, 83.53]
  radius: 5.68
robots:
- id: allround-0
  position: [69.95, 97.53]
  heading: 2.23
  speed: 1.05
  turn_rate: 0.57
  capabilities: [push, grip, lift]
  capacity: 3.07
  operating_cost: 2.74
  detection_range: 7.48
- id: pusher-1
  position: [58.26, 1.59]
  heading: 3.06
  speed: 0.83
  turn_rate: 0.31
  capabilities: [push]
  capacity: 3.35
  operating_cost: 1.08
  detection_range: 7.14
- id: gripper-2
  position: [37.11, 86.01]
  heading: -2.46
  speed: 1.44
  turn_rate: 0.58
  capabilities: [grip]
  capacity: 1.56
  operating_cost: 1.11
  detection_range: 9.09
- id: allround-3
  position: [78.28, 19.89]
  heading: -0.94
  speed: 0.93
  turn_rate: 0.55
  capabilities: [push, grip, lift]
  capacity: 2.62
  operating_cost: 3.3
  detection_range: 8.75
- id: gripper-4
  position: [62.1, 50.31]
  heading: -3.02
  speed: 1.28
  turn_rate: 0.74
  capabilities: [grip]
  capacity: 1.26
  operating_cost: 0.89
  detection_range: 6.89
- id: lifter-5
  position: [72.48, 43.43]
  heading: -3.09
  speed: 0.7
  turn_rate: 0.51
  capabilities: [lift, push]
  capacity: 5.91
  operating_cost: 2.38
  detection_range: 7.08
- id: gripper-6
  position: [44.5, 55.27]
  heading: -2.2
  speed: 1.52
  turn_rate: 0.61
  capabilities: [grip]
  capacity: 1.08
  operating_cost: 0.88
  detection_range: 11.01
- id: allround-7
  position: [3.46, 70.83]
  heading: -1.28
  speed: 1.04
  turn_rate: 0.63
  capabilities: [push, grip, lift]
  capacity: 2.32
  operating_cost: 3.38
  detection_range: 6.38
parts:
- id: p0
  position: [37.87, 29.88]
  radius: 1.65
  weight: 2.64
  effort: 1.19
  capability: push
- id: p1
  position: [79.0, 80.66]
  radius: 1.02
  weight: 4.61
  effort: 1.82
  capability: push
- id: p2
  position: [10.45, 75.28]
  radius: 0.93
  weight: 1.04
  effort: 1.39
  capability: grip
- id: p3
  position: [90.63, 41.21]
  radius: 0.76
  weight: 8.52
  effort: 0.73
  capability: push
- id: p4
  position: [86.78, 80.8]
  radius: 1.62
  weight: 3.78
  effort: 1.53
  capability: push
- id: p5
  position: [66.95, 83.27]
  radius: 0.59
  weight: 5.13
  effort: 1.16
  capability: push
- id: p6
  position: [51.27, 21.85]
  radius: 1.7
  weight: 0.31
  effort: 0.76
  capability: grip
- id: p7
  position: [80.21, 12.15]
  radius: 1.37
  weight: 2.26
  effort: 0.62
  capability: lift
- id: p8
  position: [21.72, 71.78]
  radius: 1.28
  weight: 2.41
  effort: 1.81
  capability: lift
- id: p9
  position: [71.89, 79.54]
  radius: 1.45
  weight: 5.56
  effort: 1.64
  capability: push
- id: p10
  position: [47.96, 29.78]
  radius: 0.7
  weight: 6.63
  effort: 1.65
  capability: push
- id: p11
  position: [32.82, 28.29]
  radius: 1.63
  weight: 2.32
  effort: 1.81
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p1, p6]
- [p4, p7]
- [p5, p8]
- [p3, p9]
- [p9, p10]
- [p7, p11]
