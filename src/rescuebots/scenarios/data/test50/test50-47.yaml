name: test50-47
description: 'generated: graph none, 3 robots, 10 parts, 9 obstacles, 0 moving'
goal:
  position: [57.94, 34.68]
  radius: 6.14
obstacles:
- id: c0
  shape: circle
  position: [25.04, 40.93]
  radius: 2.67
- id: c1
  shape: circle
  position: [16.26, 11.33]
  radius: 2.33
- id: c2
  shape: circle
  position: [50.0, 75.72]
  radius: 3.84
- id: c3
  shape: circle
  position: [46.39, 59.61]
  radius: 2.63
- id: b4
  shape: rect
  min: [24.2, 0.92]
  max: [37.05, 3.73]
- id: b5
  shape: rect
  min: [22.35, 82.41]
  max: [28.74, 84.52]
- id: b6
  shape: rect
  min: [89.98, 35.26]
  max: [99.36, 41.32]
- id: b7
  shape: rect
  min: [86.87, 80.55]
  max: [94.07, 91.3]
- id: c8
  shape: circle
  position: [95.7, 10.02]
  radius: 3.25
robots:
- id: lifter-0
  position: [12.98, 58.2]
  heading: 1.58
  speed: 0.96
  turn_rate: 0.76
  capabilities: [lift, push]
  capacity: 4.06
  operating_cost: 2.36
  detection_range: 11.86
- id: gripper-1
  position: [36.66, 85.37]
  heading: -0.86
  speed: 1.19
  turn_rate: 0.49
  capabilities: [grip]
  capacity: 1.29
  operating_cost: 1.11
  detection_range: 7.9
- id: pusher-2
  position: [62.64, 49.32]
  heading: 1.18
  speed: 0.91
  turn_rate: 0.46
  capabilities: [push]
  capacity: 3.79
  operating_cost: 1.16
  detection_range: 10.07
parts:
- id: p0
  position: [76.07, 5.89]
  radius: 1.7
  weight: 0.77
  effort: 1.46
  capability: grip
- id: p1
  position: [73.9, 59.0]
  radius: 1.55
  weight: 1.1
  effort: 1.73
  capability: lift
- id: p2
  position: [77.4, 2.32]
  radius: 0.71
  weight: 0.88
  effort: 1.24
  capability: grip
- id: p3
  position: [9.38, 23.23]
  radius: 0.92
  weight: 2.72
  effort: 4.94
  capability: push
- id: p4
  position: [29.13, 77.3]
  radius: 0.63
  weight: 0.63
  effort: 7.29
  capability: grip
- id: p5
  position: [31.06, 37.03]
  radius: 0.6
  weight: 2.36
  effort: 1.3
  capability: lift
- id: p6
  position: [56.26, 68.07]
  radius: 1.26
  weight: 1.2
  effort: 1.93
  capability: grip
- id: p7
  position: [78.77, 12.13]
  radius: 0.56
  weight: 3.86
  effort: 2.74
  capability: lift
- id: p8
  position: [82.74, 83.38]
  radius: 1.69
  weight: 0.31
  effort: 1.5
  capability: grip
- id: p9
  position: [53.86, 60.69]
  radius: 1.69
  weight: 5.9
  effort: 2.29
  capability: push
