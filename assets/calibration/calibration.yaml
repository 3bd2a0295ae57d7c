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
    commit: 4b7ff33
    date: 2026-12-17
  objects:
    train_a: {open_units: 5, time_to_90_s: 5.619, time_to_180_s: 5.814}
    train_b: {open_units: 9, time_to_90_s: 3.621, time_to_180_s: 3.857}
    object_3: {open_units: 8, time_to_90_s: 6.361, time_to_180_s: null}
    object_4: {open_units: 11, time_to_90_s: 1.548, time_to_180_s: null}
    object_5: {open_units: 8, time_to_90_s: 3.828, time_to_180_s: null}
    object_6: {open_units: 12, time_to_90_s: 0.448, time_to_180_s: 0.66}
    object_7: {open_units: 7, time_to_90_s: 4.197, time_to_180_s: null}
    object_8: {open_units: 9, time_to_90_s: 1.969, time_to_180_s: null}
lookahead:
  # the dpm_stopper's l (close when the prediction v[l] reaches the target), chosen by the sweep
  # l = 0..19 on the training objects (its trial count was not recorded); the paper's l = 19 suited
  # its robot's much longer loop latency (this simulator's is about 40 ms)
  dpm_stopper: 2
  chosen_on: [train_a, train_b]
  provenance:
    source: slipsim evaluate --lookahead-sweep --objects train_a,train_b --target-deg 90
    seed: 1
    commit: b1c7011
    date: 2026-12-14
