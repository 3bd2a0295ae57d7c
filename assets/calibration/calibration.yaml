# The calibration of the bundled objects (format: "Calibration file" in assets/README.md).
# `tools/run reproduce` writes a fresh one to out/reproduce/calibration.yaml (tools/write_calibration.py)
# and uses it for its later steps; copy it here to ship new values.
format: slipsim-calibration-1
openings:
  # the paper's grid search: after a full grasp, the smallest opening in 0..15 units at which the
  # object slips past 90 deg within 7 s; times from the slope, null = not within 7 s
  provenance:
    source: slipsim gridsearch --object ID
    seed: 1
    commit: 8345365
    date: 2026-12-17T08:36:01Z
  objects:
    train_a: {open_units: 5, time_to_90_s: 4.69, time_to_180_s: 4.89}
    train_b: {open_units: 9, time_to_90_s: 2.25, time_to_180_s: 2.48}
    object_3: {open_units: 8, time_to_90_s: 6.46, time_to_180_s: null}
    object_4: {open_units: 11, time_to_90_s: 1.07, time_to_180_s: null}
    object_5: {open_units: 8, time_to_90_s: 2.66, time_to_180_s: null}
    object_6: {open_units: 11, time_to_90_s: 6.3, time_to_180_s: null}
    object_7: {open_units: 7, time_to_90_s: 6, time_to_180_s: null}
    object_8: {open_units: 9, time_to_90_s: 2.65, time_to_180_s: null}
lookahead:
  # the dpm_stopper's l (close when the prediction v[l] reaches the target): the l with the smallest
  # mean |offset| over the training objects in the sweep l = 0..19
  dpm_stopper: 2
  chosen_on: [train_a, train_b]
  trials: 3
  provenance:
    source: slipsim evaluate --lookahead-sweep --objects train_a,train_b --trials 3 --target-deg 90
    seed: 1
    commit: 8345365
    date: 2026-12-17T08:36:01Z
