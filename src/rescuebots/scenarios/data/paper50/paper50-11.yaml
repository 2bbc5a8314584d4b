name: paper50-11
description: 'generated: graph none, 4 robots, 12 parts, 5 obstacles, 3 moving'
goal:
  position: [36.42, 53.72]
  radius: 5.97
obstacles:
- id: b0
  shape: rect
  min: [56.26, 83.59]
  max: [59.42, 87.29]
- id: b1
  shape: rect
  min: [32.1, 1.18]
  max: [45.39, 7.55]
- id: c2
  shape: circle
  position: [7.46, 7.24]
  radius: 3.93
- id: b3
  shape: rect
  min: [19.18, 16.38]
  max: [26.8, 25.49]
- id: c4
  shape: circle
  position: [66.67, 40.45]
  radius: 5.56
dynamic_obstacles:
- id: d0
  position: [76.43, 63.93]
  radius: 1.89
  speed: 0.51
  heading: 2.46
- id: d1
  position: [25.57, 68.65]
  radius: 1.87
  speed: 0.49
  heading: -0.52
- id: d2
  position: [94.59, 16.89]
  radius: 1.61
  speed: 0.76
  heading: -0.88
robots:
- id: pusher-0
  position: [73.81, 83.92]
  heading: -0.44
  speed: 1.01
  turn_rate: 0.71
  capabilities: [push]
  capacity: 2.53
  operating_cost: 0.98
  detection_range: 12.52
- id: lifter-1
  position: [62.68, 50.45]
  heading: -1.47
  speed: 0.88
  turn_rate: 0.42
  capabilities: [lift, push]
  capacity: 4.38
  operating_cost: 2.22
  detection_range: 7.64
- id: allround-2
  position: [76.3, 42.71]
  heading: 3.1
  speed: 1.16
  turn_rate: 0.58
  capabilities: [push, grip, lift]
  capacity: 3.07
  operating_cost: 3.38
  detection_range: 10.69
- id: gripper-3
  position: [51.61, 10.46]
  heading: -1.42
  speed: 1.13
  turn_rate: 0.41
  capabilities: [grip]
  capacity: 1.59
  operating_cost: 1.13
  detection_range: 13.91
parts:
- id: p0
  position: [88.19, 57.11]
  radius: 1.21
  weight: 1.93
  effort: 0.64
  capability: push
- id: p1
  position: [15.85, 84.41]
  radius: 0.52
  weight: 0.5
  effort: 1.04
  capability: grip
- id: p2
  position: [73.74, 35.61]
  radius: 0.83
  weight: 6.51
  effort: 1.08
  capability: lift
- id: p3
  position: [47.7, 15.57]
  radius: 1.44
  weight: 1.15
  effort: 5.76
  capability: grip
- id: p4
  position: [56.39, 52.63]
  radius: 1.76
  weight: 1.84
  effort: 0.86
  capability: lift
- id: p5
  position: [78.96, 59.08]
  radius: 1.27
  weight: 5.88
  effort: 1.42
  capability: lift
- id: p6
  position: [39.42, 90.17]
  radius: 0.69
  weight: 6.77
  effort: 1.75
  capability: lift
- id: p7
  position: [4.56, 36.4]
  radius: 0.77
  weight: 1.3
  effort: 1.78
  capability: lift
- id: p8
  position: [53.69, 61.8]
  radius: 0.78
  weight: 2.33
  effort: 2.51
  capability: grip
- id: p9
  position: [87.43, 31.3]
  radius: 0.86
  weight: 2.66
  effort: 1.82
  capability: lift
- id: p10
  position: [8.16, 47.14]
  radius: 0.65
  weight: 1.14
  effort: 1.46
  capability: grip
- id: p11
  position: [57.05, 61.78]
  radius: 0.53
  weight: 1.92
  effort: 1.73
  capability: push
