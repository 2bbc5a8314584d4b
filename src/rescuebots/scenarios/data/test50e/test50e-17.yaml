name: test50e-17
description: 'generated: graph none, 3 robots, 7 parts, 11 obstacles, 2 moving'
goal:
  position: [41.62, 33.0]
  radius: 5.61
obstacles:
- id: b0
  shape: rect
  min: [25.2, 77.22]
  max: [35.54, 90.78]
- id: b1
  shape: rect
  min: [24.21, 74.89]
  max: [32.74, 85.46]
- id: c2
  shape: circle
  position: [27.45, 68.79]
  radius: 5.36
- id: c3
  shape: circle
  position: [84.01, 41.4]
  radius: 2.11
- id: b5
  shape: rect
  min: [75.89, 7.62]
  max: [85.5, 9.92]
- id: b6
  shape: rect
  min: [6.92, 91.95]
  max: [18.68, 98.19]
- id: c7
  shape: circle
  position: [68.83, 11.97]
  radius: 5.64
- id: c8
  shape: circle
  position: [79.96, 16.21]
  radius: 2.82
- id: c9
  shape: circle
  position: [18.39, 53.77]
  radius: 5.65
- id: c10
  shape: circle
  position: [65.73, 67.77]
  radius: 2.93
- id: c11
  shape: circle
  position: [21.49, 62.52]
  radius: 5.93
dynamic_obstacles:
- id: d0
  position: [94.69, 72.85]
  radius: 2.27
  speed: 0.7
  heading: -1.04
- id: d1
  position: [50.74, 48.35]
  radius: 2.35
  speed: 0.59
  heading: 1.99
robots:
- id: pusher-0
  position: [59.97, 89.97]
  heading: -2.34
  speed: 1.21
  turn_rate: 0.54
  capabilities: [push]
  capacity: 3.84
  operating_cost: 0.86
  detection_range: 6.71
- id: lifter-1
  position: [31.45, 54.74]
  heading: 0.24
  speed: 0.64
  turn_rate: 0.73
  capabilities: [lift, push]
  capacity: 3.62
  operating_cost: 2.21
  detection_range: 13.25
- id: gripper-2
  position: [57.38, 79.67]
  heading: 2.29
  speed: 1.33
  turn_rate: 0.45
  capabilities: [grip]
  capacity: 1.35
  operating_cost: 1.19
  detection_range: 6.91
parts:
- id: p0
  position: [80.34, 63.35]
  radius: 1.55
  weight: 2.63
  effort: 4.99
  capability: lift
- id: p1
  position: [44.53, 63.57]
  radius: 0.94
  weight: 3.11
  effort: 0.89
  capability: push
- id: p2
  position: [74.39, 3.07]
  radius: 1.93
  weight: 0.82
  effort: 1.61
  capability: grip
- id: p3
  position: [64.12, 85.71]
  radius: 1.94
  weight: 5.34
  effort: 0.71
  capability: push
- id: p4
  position: [55.79, 63.71]
  radius: 0.89
  weight: 0.76
  effort: 1.19
  capability: grip
- id: p5
  position: [56.0, 46.69]
  radius: 0.82
  weight: 0.32
  effort: 12.79
  capability: grip
- id: p6
  position: [76.54, 94.1]
  radius: 1.09
  weight: 6.11
  effort: 1.73
  capability: push
