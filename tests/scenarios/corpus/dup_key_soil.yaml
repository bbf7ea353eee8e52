kind: soil
name: dup-key-soil
surface: hard
friction_coefficient: 0.8
friction_coefficient: 0.9
