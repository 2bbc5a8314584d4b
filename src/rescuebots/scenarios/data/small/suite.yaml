name: small
seed: 11
count: 20
generator:
  team:
  - 2
  - 4
  parts:
  - 1
  - 4
  obstacles:
  - 0
  - 3
  dynamic:
  - 0
  - 1
  heavy_share: 0.25
  hard_share: 0.2
  concave_share: 0.2
  world:
  - 100.0
  - 100.0
  detection:
  - 6.0
  - 14.0
  shapes:
  - chain
  - tree
  - star
  - none
