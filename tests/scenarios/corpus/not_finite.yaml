kind: scenario
name: not_finite
terrain:
  soil: concrete-dry
duration: .inf
