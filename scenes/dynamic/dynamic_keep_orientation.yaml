format: slipsim-scene-1
name: dynamic_keep_orientation
description: >
  Dynamic experiment (a) of the paper (Fig. 4, top): Training B is grasped, opened by its grid-searched opening (assets/calibration)
  and given the 10 deg slope; it slips until the DPM-estimated world tilt reaches 30 deg, is caught
  there, then the wrist turns back by 92 deg at a nominal 20 deg/s (slower when the object lags, faster
  when it runs ahead) while the grip (the position register, -1..+3 units around the opening) is loosened
  and tightened so that slip keeps the object's world orientation (the DPM's in-hand angle + the tool
  rotation from the TCP pose). Metric: max_orientation_drift_deg
  from the start of the hold. Try --set controller.params.estimator=oracle for the ground-truth baseline.
seed: 1
world:
  dt_ms: 1.0
  solver_iterations: 100
experiment:
  object: train_b
  object_tilt_deg: 0
  control_rate_hz: 100
  target_deg: 30
  grasp:
    slope_deg: 10
  latency:
    tactile_frame_period_ms: 10
    ur_cycle_ms: 8
    gripper_latency_ms: 8
    closing_speed_mm_per_s: 150
  duration_s: 9
controller:
  name: hold_orientation
  params:
    model: out/reproduce/paper_input/model.pt   # the paper's raw-taxel input (tools/run reproduce step 8)
    hold_tilt_deg: 30
    turn_deg: 92
    turn_rate_deg_s: 20
    rate_gain_per_s: 3
    hold_start_units: 2
    lookahead: 5
metrics: [final_angle_deg, max_tool_rotation_deg, max_orientation_drift_deg, step_latency_p99_us, wall_time_s]
