format: slipsim-scene-1
name: stop_object_7
description: >
  The paper's stopping experiment with object 7 (194 g, rigid; never trained on): full grasp, open by its grid-searched opening (assets/calibration),
  validate by 5 DPM predictions below 90 deg, 10 deg slope, close the gripper when the DPM's
  v[l] reaches 90 deg, l the calibrated lookahead. Train a model first (tools/run reproduce) or set
  controller.params.model=FILE; try --controller oracle_stopper or timed_stopper for the baselines.
seed: 1
world:
  dt_ms: 1.0
  solver_iterations: 100
experiment:
  object: object_7
  object_tilt_deg: 0
  control_rate_hz: 100
  target_deg: 90
  grasp:
    slope_deg: 10
  latency:
    tactile_frame_period_ms: 10
    ur_cycle_ms: 8
    gripper_latency_ms: 8
    closing_speed_mm_per_s: 150
  duration_s: 10
controller:
  name: dpm_stopper
  params:
    model: out/reproduce/model.pt
metrics: [final_angle_deg, offset_deg, max_angle_deg, stop_time_s, step_latency_p99_us, wall_time_s]
