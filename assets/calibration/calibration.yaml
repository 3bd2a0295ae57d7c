# The calibration of the bundled objects (format: "Calibration file" in assets/README.md),
# written by tools/write_calibration.py (tools/run reproduce).
format: slipsim-calibration-1
openings:
  # the paper's grid search: after a full grasp, the smallest opening in 0..15 units at which the
  # object slips past 90 deg within 7 s; times from the slope, null = not within 7 s; the openings
  # hold for the physics step they were searched at
  physics_step_ms: 1
  provenance:
    source: slipsim gridsearch --object ID
    seed: 1
    commit: 2dbfcc3
    date: 2026-12-24T02:16:02Z
  objects:
    train_a: {open_units: 3, time_to_90_s: 1.75, time_to_180_s: null}
    train_b: {open_units: 5, time_to_90_s: 2.42, time_to_180_s: null}
    object_3: {open_units: 6, time_to_90_s: 1.63, time_to_180_s: 4.77}
    object_4: {open_units: 9, time_to_90_s: 1.92, time_to_180_s: 5.08}
    object_5: {open_units: 4, time_to_90_s: 2.59, time_to_180_s: null}
    object_6: {open_units: 9, time_to_90_s: 2.15, time_to_180_s: 6.6}
    object_7: {open_units: 3, time_to_90_s: 2.05, time_to_180_s: null}
    object_8: {open_units: 7, time_to_90_s: 1.55, time_to_180_s: 4.4}
lookahead:
  # the dpm_stopper's l (close when the prediction v[l] reaches the target): the l with the smallest
  # mean |offset| over the training objects in the sweep l = 0..19
  dpm_stopper: 2
  chosen_on: [train_a, train_b]
  trials: 3
  provenance:
    source: slipsim evaluate --lookahead-sweep --objects train_a,train_b --trials 3 --target-deg 90
    seed: 1
    commit: 2dbfcc3
    date: 2026-12-24T02:16:02Z
