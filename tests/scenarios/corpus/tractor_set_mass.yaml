kind: scenario
name: tractor_set_mass
terrain:
  soil: concrete-dry
tractor_set:
  mass: -1 kg
duration: 1 s
