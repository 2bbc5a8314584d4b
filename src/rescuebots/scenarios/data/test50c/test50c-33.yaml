name: test50c-33
description: 'generated: graph star, 4 robots, 9 parts, 8 obstacles, 0 moving'
goal:
  position: [32.19, 55.44]
  radius: 6.93
obstacles:
- id: c0
  shape: circle
  position: [32.63, 26.66]
  radius: 4.27
- id: b1
  shape: rect
  min: [66.41, 69.52]
  max: [71.6, 81.53]
- id: b2
  shape: rect
  min: [58.09, 10.28]
  max: [67.48, 20.66]
- id: c3
  shape: circle
  position: [7.45, 49.49]
  radius: 3.19
- id: b4
  shape: rect
  min: [15.45, 83.25]
  max: [18.35, 94.7]
- id: b5
  shape: rect
  min: [4.66, 2.63]
  max: [10.66, 14.6]
- id: c6
  shape: circle
  position: [47.94, 7.77]
  radius: 5.31
- id: c7
  shape: circle
  position: [40.93, 77.77]
  radius: 3.13
robots:
- id: lifter-0
  position: [30.84, 53.8]
  heading: 0.9
  speed: 0.69
  turn_rate: 0.4
  capabilities: [lift, push]
  capacity: 5.41
  operating_cost: 2.21
  detection_range: 10.52
- id: allround-1
  position: [96.48, 10.4]
  heading: -1.73
  speed: 0.97
  turn_rate: 0.7
  capabilities: [push, grip, lift]
  capacity: 3.1
  operating_cost: 2.47
  detection_range: 13.06
- id: pusher-2
  position: [53.42, 57.19]
  heading: -0.73
  speed: 0.82
  turn_rate: 0.79
  capabilities: [push]
  capacity: 3.86
  operating_cost: 1.13
  detection_range: 10.76
- id: gripper-3
  position: [40.35, 34.2]
  heading: 1.03
  speed: 1.53
  turn_rate: 0.59
  capabilities: [grip]
  capacity: 1.92
  operating_cost: 1.04
  detection_range: 8.37
parts:
- id: p0
  position: [85.84, 56.38]
  radius: 1.51
  weight: 4.16
  effort: 0.77
  capability: push
- id: p1
  position: [42.23, 32.27]
  radius: 1.06
  weight: 1.91
  effort: 1.57
  capability: grip
- id: p2
  position: [45.81, 21.94]
  radius: 1.46
  weight: 0.87
  effort: 1.14
  capability: push
- id: p3
  position: [68.28, 32.24]
  radius: 0.71
  weight: 0.4
  effort: 1.98
  capability: grip
- id: p4
  position: [72.28, 31.19]
  radius: 1.78
  weight: 1.02
  effort: 13.9
  capability: lift
- id: p5
  position: [47.06, 72.6]
  radius: 0.8
  weight: 4.35
  effort: 3.26
  capability: push
- id: p6
  position: [43.6, 66.48]
  radius: 1.03
  weight: 1.37
  effort: 1.62
  capability: lift
- id: p7
  position: [84.39, 41.89]
  radius: 1.33
  weight: 2.55
  effort: 6.6
  capability: lift
- id: p8
  position: [7.15, 57.43]
  radius: 0.97
  weight: 3.31
  effort: 1.76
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
