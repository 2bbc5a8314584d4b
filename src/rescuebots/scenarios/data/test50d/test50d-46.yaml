name: test50d-46
description: 'generated: graph random, 3 robots, 4 parts, 6 obstacles, 0 moving'
goal:
  position: [30.84, 30.39]
  radius: 5.18
obstacles:
- id: b1
  shape: rect
  min: [73.5, 47.06]
  max: [76.55, 54.33]
- id: c3
  shape: circle
  position: [71.9, 30.9]
  radius: 5.98
- id: b4
  shape: rect
  min: [38.9, 18.4]
  max: [51.19, 21.23]
- id: c5
  shape: circle
  position: [76.48, 26.47]
  radius: 3.61
- id: c6
  shape: circle
  position: [71.35, 69.71]
  radius: 4.38
- id: c7
  shape: circle
  position: [55.23, 91.0]
  radius: 3.89
robots:
- id: lifter-0
  position: [31.08, 61.0]
  heading: 2.78
  speed: 0.7
  turn_rate: 0.42
  capabilities: [lift, push]
  capacity: 3.92
  operating_cost: 1.98
  detection_range: 13.92
- id: gripper-1
  position: [96.48, 68.99]
  heading: -0.03
  speed: 1.06
  turn_rate: 0.51
  capabilities: [grip]
  capacity: 1.97
  operating_cost: 1.1
  detection_range: 11.5
- id: pusher-2
  position: [26.78, 66.29]
  heading: 2.66
  speed: 0.93
  turn_rate: 0.33
  capabilities: [push]
  capacity: 2.21
  operating_cost: 1.19
  detection_range: 10.17
parts:
- id: p0
  position: [16.29, 53.81]
  radius: 1.1
  weight: 0.47
  effort: 1.2
  capability: grip
- id: p1
  position: [71.59, 11.88]
  radius: 0.91
  weight: 0.67
  effort: 0.85
  capability: grip
- id: p2
  position: [27.77, 48.86]
  radius: 1.73
  weight: 3.0
  effort: 1.39
  capability: lift
- id: p3
  position: [19.42, 35.69]
  radius: 0.71
  weight: 3.4
  effort: 1.71
  capability: push
edges:
- [p0, p1]
- [p1, p2]
- [p1, p3]
