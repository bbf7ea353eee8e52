kind: study
name: study_unknown_soil
scenario: ../../../scenarios/step_steer.yaml
grid:
  terrain.soil: [concrete-dry, marsh]
