name: test50-38
description: 'generated: graph tree, 6 robots, 12 parts, 2 obstacles, 3 moving'
goal:
  position: [59.95, 37.79]
  radius: 6.7
obstacles:
- id: c0
  shape: circle
  position: [42.89, 29.52]
  radius: 3.39
- id: c1
  shape: circle
  position: [90.04, 10.24]
  radius: 2.22
dynamic_obstacles:
- id: d0
  position: [28.24, 77.3]
  radius: 1.85
  speed: 0.29
  heading: 2.29
- id: d1
  position: [95.42, 15.4]
  radius: 1.83
  speed: 0.64
  heading: -0.97
- id: d2
  position: [47.11, 20.86]
  radius: 1.59
  speed: 0.25
  heading: -1.7
robots:
- id: gripper-0
  position: [46.03, 23.92]
  heading: 1.2
  speed: 1.07
  turn_rate: 0.34
  capabilities: [grip]
  capacity: 1.9
  operating_cost: 1.08
  detection_range: 7.28
- id: allround-1
  position: [17.92, 12.29]
  heading: 0.52
  speed: 0.98
  turn_rate: 0.74
  capabilities: [push, grip, lift]
  capacity: 2.11
  operating_cost: 2.6
  detection_range: 12.29
- id: pusher-2
  position: [56.72, 18.39]
  heading: 3.06
  speed: 0.84
  turn_rate: 0.58
  capabilities: [push]
  capacity: 2.59
  operating_cost: 0.83
  detection_range: 8.78
- id: lifter-3
  position: [10.66, 6.49]
  heading: 2.4
  speed: 0.71
  capabilities: [lift, push]
  capacity: 5.41
  operating_cost: 1.65
  detection_range: 7.25
- id: lifter-4
  position: [14.28, 51.75]
  heading: 0.25
  speed: 0.96
  turn_rate: 0.35
  capabilities: [lift, push]
  capacity: 5.59
  operating_cost: 2.09
  detection_range: 8.0
- id: allround-5
  position: [26.88, 92.7]
  heading: -0.28
  speed: 0.9
  turn_rate: 0.7
  capabilities: [push, grip, lift]
  capacity: 3.0
  operating_cost: 2.85
  detection_range: 6.86
parts:
- id: p0
  position: [6.48, 8.55]
  radius: 0.7
  weight: 4.32
  effort: 3.71
  capability: lift
- id: p1
  position: [6.02, 26.33]
  radius: 1.47
  weight: 0.99
  effort: 1.63
  capability: push
- id: p2
  position: [29.72, 13.83]
  radius: 1.06
  weight: 2.5
  effort: 0.63
  capability: push
- id: p3
  position: [4.11, 9.51]
  radius: 1.1
  weight: 0.85
  effort: 1.2
  capability: grip
- id: p4
  position: [7.41, 62.08]
  radius: 1.57
  weight: 4.47
  effort: 1.16
  capability: push
- id: p5
  position: [12.93, 71.49]
  radius: 0.74
  weight: 4.01
  effort: 3.7
  capability: lift
- id: p6
  position: [17.16, 61.64]
  radius: 1.64
  weight: 3.86
  effort: 1.47
  capability: grip
- id: p7
  position: [68.98, 50.6]
  radius: 1.47
  weight: 6.28
  effort: 1.2
  capability: lift
- id: p8
  position: [84.87, 48.65]
  radius: 1.15
  weight: 6.6
  effort: 1.07
  capability: push
- id: p9
  position: [59.55, 64.96]
  radius: 0.55
  weight: 0.76
  effort: 7.38
  capability: grip
- id: p10
  position: [31.6, 31.34]
  radius: 1.91
  weight: 1.48
  effort: 1.76
  capability: grip
- id: p11
  position: [40.24, 10.41]
  radius: 1.43
  weight: 1.5
  effort: 0.69
  capability: grip
edges:
- [p0, p1]
- [p1, p2]
- [p1, p3]
- [p1, p4]
- [p0, p5]
- [p5, p6]
- [p3, p7]
- [p5, p8]
- [p1, p9]
- [p7, p10]
- [p3, p11]
