format: slipsim-scene-1
name: dynamic_centrifugal
description: >
  Dynamic experiment (b) of the paper (Fig. 4, bottom): Training B is grasped and opened by its grid-searched opening (assets/calibration)
  with no wrist slope; the base joint swings (speed ramped at 180 deg/s^2 up to the UR5's 180 deg/s, the other
  joints still), its centripetal acceleration pushes the object out in front of the fingertips and
  gravity joins in; the gripper closes when the DPM's v[l] reaches 90 deg (l the calibrated lookahead of
  the stopping experiments, assets/calibration) and the arm brakes. The tool
  never rotates about the grasp axis (max_tool_rotation_deg ~ 0). Try
  --set controller.params.estimator=oracle for the ground-truth baseline.
seed: 1
world:
  dt_ms: 1.0
  solver_iterations: 100
experiment:
  object: train_b
  object_tilt_deg: 0
  control_rate_hz: 100
  target_deg: 90
  grasp:
    slope_deg: 0
  latency:
    tactile_frame_period_ms: 10
    ur_cycle_ms: 8
    gripper_latency_ms: 8
    closing_speed_mm_per_s: 150
  duration_s: 5
controller:
  name: centrifugal_whip
  params:
    model: out/reproduce/paper_input/model.pt   # the paper's raw-taxel input (tools/run reproduce step 8)
    ramp_acceleration_deg_s2: 180
    swing_deg: 540
metrics: [final_angle_deg, offset_deg, max_angle_deg, stop_time_s, max_tool_rotation_deg, step_latency_p99_us, wall_time_s]
