format: slipsim-scene-1
name: stop_retarget
description: >
  Timed events: Training B in the stopping experiment with the oracle baseline (the true angle: an
  upper bound, marked ORACLE in every output), its target moved from 90 to 60 deg at 1.5 s, while the
  object still creeps after the slope; the metrics' offset is measured from the new target. Swap in
  --controller dpm_stopper --param model=FILE to see the learned stopper follow the same event.
seed: 1
experiment:
  object: train_b
  target_deg: 90
  duration_s: 6
controller:
  name: oracle_stopper
events:
  - at_s: 1.5
    target_deg: 60
metrics: [final_angle_deg, offset_deg, stop_time_s]
