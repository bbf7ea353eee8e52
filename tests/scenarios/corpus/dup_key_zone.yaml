kind: scenario
name: dup_key_zone
terrain:
  soil: concrete-dry
  zones:
    - {name: patch, soil: lete-sand, soil: grenville-loam-24, rectangle: [[0, -2], [5, 2]]}
duration: 2 s
