name: test50b-18
description: 'generated: graph cart, 4 robots, 10 parts, 5 obstacles, 3 moving'
goal:
  position: [55.25, 54.49]
  radius: 7.46
obstacles:
- id: b1
  shape: rect
  min: [73.25, 9.79]
  max: [87.16, 21.07]
- id: c3
  shape: circle
  position: [13.89, 17.61]
  radius: 3.48
- id: b4
  shape: rect
  min: [18.09, 6.25]
  max: [25.92, 11.0]
- id: c5
  shape: circle
  position: [77.63, 52.68]
  radius: 3.61
- id: c6
  shape: circle
  position: [71.72, 67.39]
  radius: 3.33
dynamic_obstacles:
- id: d0
  position: [36.84, 19.81]
  radius: 1.55
  heading: -0.44
- id: d1
  position: [50.72, 21.66]
  radius: 1.2
  speed: 0.44
  heading: 0.37
  motion: random_walk
- id: d2
  position: [60.99, 84.39]
  radius: 2.07
  speed: 0.21
  heading: 2.82
  motion: random_walk
robots:
- id: allround-0
  position: [65.06, 46.71]
  heading: 0.03
  speed: 0.91
  turn_rate: 0.57
  capabilities: [push, grip, lift]
  capacity: 3.36
  operating_cost: 2.92
  detection_range: 12.87
- id: gripper-1
  position: [17.03, 45.94]
  heading: -2.14
  speed: 1.08
  turn_rate: 0.61
  capabilities: [grip]
  capacity: 1.94
  operating_cost: 1.03
  detection_range: 13.75
- id: lifter-2
  position: [72.62, 86.99]
  heading: 0.79
  speed: 0.94
  turn_rate: 0.61
  capabilities: [lift, push]
  capacity: 5.33
  operating_cost: 2.39
  detection_range: 12.01
- id: pusher-3
  position: [32.93, 36.47]
  heading: 0.57
  speed: 1.28
  turn_rate: 0.7
  capabilities: [push]
  capacity: 3.42
  operating_cost: 1.05
  detection_range: 12.25
parts:
- id: wheel-1
  position: [62.7, 95.28]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [12.92, 66.52]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [85.1, 58.25]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [88.1, 42.6]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [92.61, 34.3]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [20.51, 28.44]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [65.53, 20.54]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [44.31, 64.42]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [5.89, 13.9]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [49.87, 78.49]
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
