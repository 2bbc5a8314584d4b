name: smoke-02
description: 'generated: graph star, 4 robots, 4 parts, 2 obstacles, 0 moving'
goal:
  position: [41.12, 47.81]
  radius: 7.8
obstacles:
- id: c0
  shape: circle
  position: [40.58, 7.96]
  radius: 2.55
- id: b1
  shape: rect
  min: [51.53, 87.65]
  max: [54.05, 91.83]
robots:
- id: lifter-0
  position: [97.83, 76.69]
  heading: 1.23
  speed: 0.95
  turn_rate: 0.45
  capabilities: [lift, push]
  capacity: 3.15
  operating_cost: 2.1
  detection_range: 11.03
- id: allround-1
  position: [37.82, 23.81]
  heading: -1.15
  speed: 0.84
  turn_rate: 0.67
  capabilities: [push, grip, lift]
  capacity: 2.23
  operating_cost: 3.5
  detection_range: 8.25
- id: pusher-2
  position: [95.62, 95.35]
  heading: -2.88
  speed: 0.85
  turn_rate: 0.32
  capabilities: [push]
  capacity: 3.31
  operating_cost: 0.88
  detection_range: 7.3
- id: gripper-3
  position: [4.55, 3.41]
  heading: -0.83
  speed: 1.18
  turn_rate: 0.58
  capabilities: [grip]
  capacity: 1.86
  operating_cost: 1.05
  detection_range: 13.6
parts:
- id: p0
  position: [76.43, 33.12]
  radius: 0.64
  weight: 4.25
  effort: 0.88
  capability: lift
- id: p1
  position: [46.87, 64.24]
  radius: 0.81
  weight: 4.49
  effort: 1.27
  capability: push
- id: p2
  position: [58.14, 93.22]
  radius: 0.7
  weight: 1.7
  effort: 0.7
  capability: push
- id: p3
  position: [11.54, 61.78]
  radius: 1.88
  weight: 1.2
  effort: 6.36
  capability: grip
edges:
- [p0, p1]
- [p0, p2]
- [p0, p3]
