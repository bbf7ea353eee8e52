kind: scenario
name: dup_key_scenario
terrain:
  soil: concrete-dry
duration: 2 s
duration: 3 s
