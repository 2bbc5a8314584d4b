name: cart
description: 'The paper''s example (section 3.2): assemble a cart from wheels, shafts, a bed, a handle
  and screws. Pushers move only large parts; grippers the small ones; the bed needs two robots.'
goal:
  position: [50.0, 50.0]
obstacles:
- id: rubble-1
  shape: circle
  position: [30.0, 60.0]
  radius: 5.0
- id: rubble-2
  shape: circle
  position: [70.0, 35.0]
  radius: 4.0
- id: wall-1
  shape: rect
  min: [45.0, 70.0]
  max: [60.0, 73.0]
- id: wall-2
  shape: rect
  min: [62.0, 55.0]
  max: [65.0, 68.0]
- id: slab
  shape: rect
  min: [20.0, 28.0]
  max: [32.0, 32.0]
dynamic_obstacles:
- id: dog
  position: [50.0, 30.0]
  radius: 1.5
  heading: 0.5
  motion: random_walk
robots:
- id: pusher-1
  position: [8.0, 8.0]
  heading: 0.78
  capabilities: [push]
  capacity: 3.0
- id: pusher-2
  position: [92.0, 8.0]
  heading: 2.36
  speed: 1.1
  capabilities: [push]
  capacity: 3.5
- id: gripper-1
  position: [8.0, 92.0]
  heading: -0.78
  speed: 1.4
  capabilities: [grip]
  capacity: 1.5
  detection_range: 12.0
- id: gripper-2
  position: [92.0, 92.0]
  heading: -2.36
  speed: 1.3
  capabilities: [grip]
  capacity: 1.2
  detection_range: 12.0
- id: lifter-1
  position: [50.0, 5.0]
  heading: 1.57
  speed: 0.8
  capabilities: [lift, push]
  capacity: 5.0
  detection_range: 8.0
- id: allround-1
  position: [5.0, 50.0]
  capabilities: [push, grip, lift]
  capacity: 3.0
parts:
- id: wheel-1
  position: [20.0, 75.0]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-2
  position: [80.0, 78.0]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-3
  position: [25.0, 20.0]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: wheel-4
  position: [78.0, 25.0]
  radius: 1.5
  weight: 2.0
  effort: 1.2
  capability: push
- id: shaft-1
  position: [35.0, 85.0]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: shaft-2
  position: [65.0, 15.0]
  radius: 1.2
  weight: 3.0
  effort: 1.5
  capability: lift
- id: bed
  position: [85.0, 50.0]
  radius: 2.5
  weight: 6.0
  effort: 2.0
  capability: push
- id: handle
  position: [15.0, 40.0]
  radius: 0.8
  capability: grip
- id: screw-1
  position: [60.0, 88.0]
  radius: 0.5
  weight: 0.5
  effort: 0.6
  capability: grip
- id: screw-2
  position: [40.0, 12.0]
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
