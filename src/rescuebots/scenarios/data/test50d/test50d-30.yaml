name: test50d-30
description: 'generated: graph cart, 4 robots, 10 parts, 7 obstacles, 3 moving'
goal:
  position: [67.6, 35.79]
  radius: 7.4
obstacles:
- id: b0
  shape: rect
  min: [8.98, 69.17]
  max: [19.27, 75.92]
- id: b1
  shape: rect
  min: [76.78, 77.23]
  max: [80.37, 87.1]
- id: c2
  shape: circle
  position: [70.59, 68.19]
  radius: 5.02
- id: c3
  shape: circle
  position: [16.34, 80.43]
  radius: 2.07
- id: b4
  shape: rect
  min: [83.84, 0.63]
  max: [97.8, 7.51]
- id: b5
  shape: rect
  min: [34.55, 1.88]
  max: [39.48, 9.63]
- id: c6
  shape: circle
  position: [75.64, 80.63]
  radius: 3.22
dynamic_obstacles:
- id: d0
  position: [5.65, 56.56]
  radius: 1.36
  speed: 0.74
  heading: 1.11
- id: d1
  position: [16.15, 8.58]
  radius: 1.39
  speed: 0.45
  heading: -0.53
  motion: random_walk
- id: d2
  position: [90.67, 15.63]
  radius: 1.65
  speed: 0.37
  heading: -1.28
  motion: random_walk
robots:
- id: gripper-0
  position: [20.83, 50.39]
  heading: 2.99
  speed: 1.55
  turn_rate: 0.38
  capabilities: [grip]
  capacity: 1.29
  operating_cost: 1.11
  detection_range: 7.57
- id: lifter-1
  position: [41.38, 21.72]
  heading: -0.41
  speed: 0.95
  turn_rate: 0.4
  capabilities: [lift, push]
  capacity: 4.96
  operating_cost: 1.84
  detection_range: 13.52
- id: allround-2
  position: [26.16, 8.16]
  heading: 1.99
  speed: 1.01
  turn_rate: 0.41
  capabilities: [push, grip, lift]
  capacity: 2.0
  operating_cost: 3.46
  detection_range: 13.55
- id: pusher-3
  position: [69.61, 53.27]
  heading: -1.51
  speed: 0.8
  turn_rate: 0.8
  capabilities: [push]
  capacity: 2.64
  operating_cost: 0.86
  detection_range: 9.57
parts:
- id: wheel-1
  position: [41.05, 83.78]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [81.25, 41.97]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [76.9, 20.97]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [53.95, 94.65]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [97.39, 25.25]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [58.92, 93.22]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [11.4, 33.33]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [65.05, 80.64]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [41.43, 32.38]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [51.51, 18.37]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
edges:
- [wheel-1, shaft-1]
- [wheel-2, shaft-1]
- [wheel-3, shaft-2]
- [wheel-4, shaft-2]
- [shaft-1, screw-1]
- [shaft-2, screw-2]
- [screw-1, bed]
- [screw-2, bed]
- [bed, handle]
