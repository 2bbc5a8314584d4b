name: test50d-15
description: 'generated: graph star, 8 robots, 9 parts, 8 obstacles, 1 moving'
goal:
  position: [59.77, 56.51]
  radius: 7.49
obstacles:
- id: c1
  shape: circle
  position: [34.44, 14.74]
  radius: 5.47
- id: c2
  shape: circle
  position: [74.96, 27.98]
  radius: 5.07
- id: b3
  shape: rect
  min: [24.64, 4.29]
  max: [30.62, 8.92]
- id: b4
  shape: rect
  min: [52.64, 84.99]
  max: [62.08, 92.19]
- id: c5
  shape: circle
  position: [20.09, 85.61]
  radius: 4.37
- id: b6
  shape: rect
  min: [60.76, 27.56]
  max: [68.1, 36.55]
- id: b8
  shape: rect
  min: [57.87, 85.28]
  max: [69.76, 94.51]
- id: b9
  shape: rect
  min: [3.96, 49.74]
  max: [16.64, 63.23]
dynamic_obstacles:
- id: d0
  position: [55.35, 52.83]
  radius: 1.91
  speed: 0.37
  heading: -2.36
robots:
- id: pusher-0
  position: [28.06, 55.77]
  heading: 3.11
  speed: 0.97
  turn_rate: 0.69
  capabilities: [push]
  capacity: 2.95
  operating_cost: 1.03
  detection_range: 10.26
- id: gripper-1
  position: [21.32, 10.97]
  heading: -0.58
  speed: 1.39
  turn_rate: 0.46
  capabilities: [grip]
  capacity: 1.2
  operating_cost: 0.88
  detection_range: 13.72
- id: allround-2
  position: [28.62, 72.45]
  heading: -1.08
  speed: 0.88
  turn_rate: 0.35
  capabilities: [push, grip, lift]
  capacity: 3.21
  operating_cost: 3.34
  detection_range: 8.03
- id: lifter-3
  position: [72.74, 82.62]
  heading: 0.39
  speed: 0.86
  turn_rate: 0.56
  capabilities: [lift, push]
  capacity: 5.53
  operating_cost: 2.37
  detection_range: 8.85
- id: gripper-4
  position: [81.54, 37.89]
  heading: 1.16
  speed: 1.53
  turn_rate: 0.59
  capabilities: [grip]
  capacity: 1.78
  operating_cost: 0.94
  detection_range: 10.5
- id: allround-5
  position: [15.53, 43.48]
  heading: -0.5
  speed: 1.05
  turn_rate: 0.62
  capabilities: [push, grip, lift]
  capacity: 3.41
  operating_cost: 3.37
  detection_range: 8.97
- id: pusher-6
  position: [89.16, 61.46]
  heading: 0.05
  speed: 0.88
  turn_rate: 0.49
  capabilities: [push]
  capacity: 2.68
  operating_cost: 0.99
  detection_range: 8.39
- id: gripper-7
  position: [53.26, 3.18]
  heading: -2.51
  speed: 1.23
  turn_rate: 0.31
  capabilities: [grip]
  capacity: 1.87
  operating_cost: 0.8
  detection_range: 6.06
parts:
- id: p0
  position: [2.6, 44.11]
  radius: 1.05
  weight: 5.07
  effort: 1.37
  capability: grip
- id: p1
  position: [89.5, 35.76]
  radius: 0.81
  weight: 4.16
  effort: 2.35
  capability: lift
- id: p2
  position: [38.98, 36.06]
  radius: 1.56
  weight: 1.85
  effort: 1.37
  capability: grip
- id: p3
  position: [27.84, 60.54]
  radius: 1.69
  weight: 0.58
  effort: 9.56
  capability: grip
- id: p4
  position: [36.64, 38.56]
  radius: 1.3
  weight: 3.78
  effort: 0.58
  capability: grip
- id: p5
  position: [11.79, 80.7]
  radius: 0.86
  weight: 1.69
  effort: 1.2
  capability: grip
- id: p6
  position: [54.95, 71.85]
  radius: 0.96
  weight: 1.07
  effort: 0.82
  capability: push
- id: p7
  position: [48.98, 20.8]
  radius: 0.51
  weight: 2.45
  effort: 4.3
  capability: push
- id: p8
  position: [59.77, 76.1]
  radius: 1.99
  weight: 6.12
  effort: 0.59
  capability: lift
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
- [p0, p7]
- [p0, p8]
