name: paper50-11
description: 'generated: graph none, 4 robots, 12 parts, 5 obstacles, 0 moving'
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
  position: [85.9, 86.28]
  radius: 1.39
  weight: 1.93
  effort: 0.64
  capability: push
- id: p1
  position: [25.11, 29.03]
  radius: 1.04
  weight: 2.09
  effort: 0.61
  capability: grip
- id: p2
  position: [79.15, 31.26]
  radius: 1.53
  weight: 6.1
  effort: 0.55
  capability: push
- id: p3
  position: [63.39, 96.59]
  radius: 1.71
  weight: 3.89
  effort: 0.83
  capability: lift
- id: p4
  position: [11.87, 41.95]
  radius: 1.44
  weight: 1.08
  effort: 0.84
  capability: push
- id: p5
  position: [40.02, 80.67]
  radius: 0.86
  weight: 3.84
  effort: 1.07
  capability: push
- id: p6
  position: [21.72, 4.12]
  radius: 1.42
  weight: 0.32
  effort: 1.21
  capability: grip
- id: p7
  position: [88.57, 57.18]
  radius: 0.74
  weight: 2.4
  effort: 1.9
  capability: push
- id: p8
  position: [16.64, 83.62]
  radius: 1.64
  weight: 2.39
  effort: 0.69
  capability: lift
- id: p9
  position: [73.76, 35.59]
  radius: 0.77
  weight: 7.02
  effort: 1.71
  capability: lift
- id: p10
  position: [47.66, 14.96]
  radius: 0.6
  weight: 2.33
  effort: 1.38
  capability: grip
- id: p11
  position: [56.45, 52.65]
  radius: 1.37
  weight: 5.03
  effort: 1.26
  capability: lift
