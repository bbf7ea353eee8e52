kind: scenario
name: bow_tie_zone
terrain:
  soil: concrete-dry
  zones:
    - {name: patch, soil: lete-sand, polygon: [[0, 0], [10, 10], [10, 0], [0, 10]]}
duration: 1 s
