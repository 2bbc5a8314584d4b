name: test50d-23
description: 'generated: graph none, 7 robots, 11 parts, 6 obstacles, 0 moving'
goal:
  position: [53.69, 52.29]
  radius: 6.32
obstacles:
- id: c0
  shape: circle
  position: [84.84, 11.1]
  radius: 3.65
- id: c1
  shape: circle
  position: [27.55, 37.4]
  radius: 2.85
- id: c2
  shape: circle
  position: [37.63, 90.13]
  radius: 2.94
- id: b3
  shape: rect
  min: [72.73, 64.45]
  max: [86.15, 76.27]
- id: b4
  shape: rect
  min: [41.82, 63.62]
  max: [54.1, 73.07]
- id: b5
  shape: rect
  min: [64.37, 41.64]
  max: [69.64, 45.35]
robots:
- id: gripper-0
  position: [93.85, 45.94]
  heading: 0.48
  speed: 1.59
  turn_rate: 0.56
  capabilities: [grip]
  capacity: 1.48
  operating_cost: 0.94
  detection_range: 10.81
- id: allround-1
  position: [72.58, 45.69]
  heading: -2.86
  speed: 1.17
  turn_rate: 0.37
  capabilities: [push, grip, lift]
  capacity: 3.27
  operating_cost: 3.18
  detection_range: 12.32
- id: gripper-2
  position: [51.87, 96.13]
  heading: 0.82
  speed: 1.58
  turn_rate: 0.35
  capabilities: [grip]
  capacity: 1.88
  operating_cost: 1.12
  detection_range: 12.83
- id: lifter-3
  position: [80.46, 16.33]
  heading: -0.92
  speed: 0.79
  turn_rate: 0.52
  capabilities: [lift, push]
  capacity: 3.21
  operating_cost: 1.94
  detection_range: 10.85
- id: pusher-4
  position: [93.14, 90.94]
  heading: -1.26
  speed: 0.97
  turn_rate: 0.52
  capabilities: [push]
  capacity: 3.3
  operating_cost: 1.1
  detection_range: 9.61
- id: gripper-5
  position: [90.01, 40.06]
  heading: 0.53
  speed: 1.21
  turn_rate: 0.79
  capabilities: [grip]
  capacity: 1.98
  operating_cost: 0.88
  detection_range: 10.1
- id: lifter-6
  position: [58.4, 65.54]
  heading: 2.38
  speed: 0.74
  turn_rate: 0.56
  capabilities: [lift, push]
  capacity: 3.73
  operating_cost: 2.02
  detection_range: 11.48
parts:
- id: p0
  position: [27.29, 54.53]
  radius: 1.79
  weight: 2.47
  effort: 1.43
  capability: push
- id: p1
  position: [21.1, 48.38]
  radius: 0.82
  weight: 4.86
  effort: 2.63
  capability: push
- id: p2
  position: [3.26, 42.38]
  radius: 1.13
  weight: 3.99
  effort: 3.25
  capability: lift
- id: p3
  position: [46.35, 23.81]
  radius: 0.68
  weight: 4.62
  effort: 1.92
  capability: grip
- id: p4
  position: [9.95, 64.67]
  radius: 1.2
  weight: 4.5
  effort: 1.26
  capability: lift
- id: p5
  position: [15.05, 77.7]
  radius: 1.81
  weight: 1.13
  effort: 1.25
  capability: lift
- id: p6
  position: [17.35, 26.13]
  radius: 1.73
  weight: 1.74
  effort: 1.64
  capability: push
- id: p7
  position: [80.72, 44.93]
  radius: 0.52
  weight: 2.61
  effort: 1.35
  capability: lift
- id: p8
  position: [5.64, 30.08]
  radius: 0.68
  weight: 3.29
  effort: 1.27
  capability: push
- id: p9
  position: [3.71, 32.81]
  radius: 1.52
  weight: 4.63
  effort: 1.31
  capability: lift
- id: p10
  position: [10.27, 38.86]
  radius: 1.92
  weight: 2.47
  effort: 0.99
  capability: push
