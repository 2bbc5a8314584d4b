name: test50e-11
description: 'generated: graph none, 4 robots, 4 parts, 10 obstacles, 0 moving'
goal:
  position: [33.83, 64.66]
  radius: 7.42
obstacles:
- id: b0
  shape: rect
  min: [80.54, 54.11]
  max: [93.81, 58.01]
- id: c1
  shape: circle
  position: [15.34, 60.02]
  radius: 5.58
- id: b2
  shape: rect
  min: [68.86, 12.22]
  max: [76.63, 25.39]
- id: b3
  shape: rect
  min: [27.03, 96.14]
  max: [39.6, 98.24]
- id: b4
  shape: rect
  min: [62.89, 51.37]
  max: [68.7, 61.15]
- id: c5
  shape: circle
  position: [79.32, 75.55]
  radius: 4.03
- id: b6
  shape: rect
  min: [39.12, 38.82]
  max: [46.42, 52.44]
- id: c7
  shape: circle
  position: [56.39, 91.0]
  radius: 2.11
- id: c8
  shape: circle
  position: [56.66, 81.37]
  radius: 3.88
- id: c9
  shape: circle
  position: [46.05, 20.7]
  radius: 2.1
robots:
- id: allround-0
  position: [20.93, 78.38]
  heading: -1.8
  speed: 1.06
  turn_rate: 0.75
  capabilities: [push, grip, lift]
  capacity: 2.17
  operating_cost: 3.38
  detection_range: 10.87
- id: lifter-1
  position: [15.16, 91.44]
  heading: -0.83
  speed: 0.82
  turn_rate: 0.54
  capabilities: [lift, push]
  capacity: 3.47
  operating_cost: 2.18
  detection_range: 12.44
- id: gripper-2
  position: [92.76, 88.46]
  heading: -2.91
  speed: 1.38
  turn_rate: 0.75
  capabilities: [grip]
  capacity: 1.1
  operating_cost: 1.03
  detection_range: 12.66
- id: pusher-3
  position: [18.51, 92.22]
  heading: -0.79
  speed: 1.01
  turn_rate: 0.79
  capabilities: [push]
  capacity: 3.65
  operating_cost: 1.03
  detection_range: 9.64
parts:
- id: p0
  position: [22.38, 27.69]
  radius: 1.68
  weight: 5.1
  effort: 1.86
  capability: push
- id: p1
  position: [73.51, 47.48]
  radius: 1.74
  weight: 0.99
  effort: 1.23
  capability: grip
- id: p2
  position: [63.37, 41.16]
  radius: 0.88
  weight: 0.82
  effort: 1.22
  capability: grip
- id: p3
  position: [93.03, 82.06]
  radius: 1.5
  weight: 3.26
  effort: 1.42
  capability: lift
