kind: tractor
name: unknown-tyre-model
front:
  tyre_model: spokes
