kind: scenario
name: soft-platform
terrain:
  shape: tilt_table
  soil: concrete-dry
  zones:
    - {name: loam, soil: sandy-loam-table-4.1, rectangle: [[5 m, -1 m], [6 m, 1 m]]}
duration: 10 s
