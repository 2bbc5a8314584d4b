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
  position: [51.27, 21.85]
  radius: 1.69
  weight: 2.64
  effort: 1.19
  capability: push
- id: p1
  position: [80.51, 11.78]
  radius: 0.9
  weight: 5.25
  effort: 2.03
  capability: push
- id: p2
  position: [21.37, 72.05]
  radius: 0.69
  weight: 0.61
  effort: 12.86
  capability: lift
- id: p3
  position: [72.08, 79.8]
  radius: 1.04
  weight: 2.02
  effort: 1.53
  capability: grip
- id: p4
  position: [47.95, 29.7]
  radius: 0.5
  weight: 0.65
  effort: 1.74
  capability: push
- id: p5
  position: [32.45, 27.83]
  radius: 0.62
  weight: 8.39
  effort: 1.22
  capability: lift
- id: p6
  position: [25.26, 14.89]
  radius: 1.28
  weight: 1.82
  effort: 1.06
  capability: lift
- id: p7
  position: [66.38, 37.63]
  radius: 1.48
  weight: 2.9
  effort: 1.64
  capability: grip
- id: p8
  position: [70.66, 84.24]
  radius: 1.6
  weight: 8.49
  effort: 0.7
  capability: push
- id: p9
  position: [93.34, 37.54]
  radius: 1.7
  weight: 4.54
  effort: 1.06
  capability: push
- id: p10
  position: [28.2, 8.09]
  radius: 1.83
  weight: 8.49
  effort: 1.88
  capability: push
- id: p11
  position: [83.62, 16.09]
  radius: 1.6
  weight: 4.09
  effort: 1.77
  capability: lift
edges:
- [p0, p1]
- [p1, p2]
- [p2, p3]
- [p2, p4]
- [p0, p5]
- [p1, p6]
- [p3, p7]
- [p7, p8]
- [p7, p9]
- [p8, p10]
- [p8, p11]
