format: slipsim-scene-1
name: slip_train_a
description: >
  The paper's grasp procedure with train_a: full grasp with full force, open by its grid-searched opening
  (assets/calibration), validate by touch, 10 deg initial slope, then nothing stops the slip (7 s).
seed: 1
world:
  dt_ms: 1.0
  solver_iterations: 100
slip:
  object: train_a
  slope_deg: 10
  seconds: 7
