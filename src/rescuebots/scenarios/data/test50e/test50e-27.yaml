name: test50e-27
description: 'generated: graph star, 6 robots, 11 parts, 11 obstacles, 3 moving'
goal:
  position: [46.02, 34.12]
  radius: 5.11
obstacles:
- id: b0
  shape: rect
  min: [85.3, 75.75]
  max: [89.88, 88.17]
- id: b1
  shape: rect
  min: [35.11, 67.28]
  max: [40.95, 70.91]
- id: c2
  shape: circle
  position: [54.65, 57.97]
  radius: 4.51
- id: c3
  shape: circle
  position: [88.05, 72.27]
  radius: 3.98
- id: c4
  shape: circle
  position: [52.94, 50.72]
  radius: 4.49
- id: b5
  shape: rect
  min: [12.61, 16.69]
  max: [22.43, 24.05]
- id: c6
  shape: circle
  position: [42.11, 8.28]
  radius: 2.89
- id: c8
  shape: circle
  position: [14.67, 71.31]
  radius: 5.95
- id: b9
  shape: rect
  min: [66.02, 28.49]
  max: [78.18, 34.6]
- id: c10
  shape: circle
  position: [78.02, 2.99]
  radius: 2.68
- id: b11
  shape: rect
  min: [63.27, 61.66]
  max: [67.22, 72.37]
dynamic_obstacles:
- id: d0
  position: [63.32, 17.79]
  radius: 1.16
  speed: 0.48
  heading: -1.53
- id: d1
  position: [55.68, 73.19]
  radius: 2.38
  speed: 0.38
  heading: -2.71
  motion: random_walk
- id: d2
  position: [40.19, 92.67]
  radius: 1.86
  speed: 0.26
  heading: 0.42
  motion: random_walk
robots:
- id: gripper-0
  position: [4.45, 6.38]
  heading: 2.44
  speed: 1.13
  turn_rate: 0.52
  capabilities: [grip]
  capacity: 1.39
  operating_cost: 0.84
  detection_range: 6.91
- id: lifter-1
  position: [19.24, 33.59]
  heading: -0.25
  speed: 0.63
  turn_rate: 0.38
  capabilities: [lift, push]
  capacity: 5.42
  operating_cost: 1.92
  detection_range: 12.44
- id: pusher-2
  position: [47.56, 80.41]
  heading: 2.24
  speed: 0.86
  turn_rate: 0.79
  capabilities: [push]
  capacity: 2.07
  operating_cost: 1.07
  detection_range: 6.26
- id: gripper-3
  position: [53.52, 26.53]
  heading: 0.85
  speed: 1.21
  turn_rate: 0.37
  capabilities: [grip]
  capacity: 1.33
  operating_cost: 0.92
  detection_range: 12.14
- id: allround-4
  position: [12.65, 51.79]
  heading: -0.38
  speed: 0.88
  turn_rate: 0.34
  capabilities: [push, grip, lift]
  capacity: 2.44
  operating_cost: 2.92
  detection_range: 11.78
- id: pusher-5
  position: [53.86, 40.54]
  heading: -1.41
  speed: 1.07
  capabilities: [push]
  capacity: 2.19
  operating_cost: 1.07
  detection_range: 10.98
parts:
- id: p0
  position: [36.57, 40.02]
  radius: 1.57
  weight: 2.12
  effort: 1.59
  capability: push
- id: p1
  position: [79.99, 62.01]
  radius: 1.81
  weight: 3.36
  effort: 1.88
  capability: grip
- id: p2
  position: [94.41, 88.84]
  radius: 0.97
  weight: 3.54
  effort: 1.92
  capability: lift
- id: p3
  position: [67.05, 15.18]
  radius: 0.65
  weight: 1.12
  effort: 1.47
  capability: lift
- id: p4
  position: [81.86, 93.02]
  radius: 0.61
  weight: 5.07
  effort: 1.64
  capability: push
- id: p5
  position: [51.96, 94.8]
  radius: 1.7
  weight: 2.72
  effort: 1.43
  capability: grip
- id: p6
  position: [90.05, 22.63]
  radius: 0.77
  weight: 7.61
  effort: 1.55
  capability: lift
- id: p7
  position: [79.07, 89.6]
  radius: 0.92
  weight: 2.28
  effort: 1.89
  capability: push
- id: p8
  position: [83.7, 37.4]
  radius: 1.43
  weight: 1.15
  effort: 1.79
  capability: lift
- id: p9
  position: [62.3, 86.32]
  radius: 1.72
  weight: 2.32
  effort: 1.77
  capability: grip
- id: p10
  position: [96.72, 75.74]
  radius: 1.79
  weight: 1.33
  effort: 1.47
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
- [p0, p4]
- [p0, p5]
- [p0, p6]
- [p0, p7]
- [p0, p8]
- [p0, p9]
- [p0, p10]
