format: slipsim-scene-1
name: slip_train_b
description: >
  The paper's grasp procedure with train_b: full grasp with full force, open by its grid-searched opening
  (assets/calibration), validate by touch, 10 deg initial slope, then nothing stops the slip (7 s).
seed: 1
world:
  dt_ms: 1.0
  solver_iterations: 100
slip:
  object: train_b
  slope_deg: 10
  seconds: 7
  sensor: assets/sensors/robotiq_tactile_4x7.yaml   # optional: tactile settings (these are the defaults)
