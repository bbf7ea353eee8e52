kind: study
name: dup_key_grid
scenario: ../../../scenarios/step_steer.yaml
grid:
  duration: [1 s, 2 s]
  duration: [3 s]
