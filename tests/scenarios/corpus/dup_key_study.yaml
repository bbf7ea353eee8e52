kind: study
name: dup_key_study
name: dup_key_study_again
scenario: ../../../scenarios/step_steer.yaml
grid:
  duration: [1 s, 2 s]
