format: slipsim-scene-1
name: faults_protective_stop
description: >
  Fault injection: Training B in the stopping experiment, and the arm stops itself (a UR protective
  stop) at 1.5 s, during the free slip before the timed stopper would close. The control loop ends the
  episode on the first observation at or after the stop: the run reports failed with the reason, as it
  would on the real cell. Swap in --controller dpm_stopper --param model=FILE to see the learned stopper
  face the same fault, or move the fault with --set faults.protective_stop_s=T; other faults:
  faults.gripper_fault_s, faults.stale_state_s, faults.drop_tactile_s.
seed: 1
experiment:
  object: train_b
  target_deg: 90
  duration_s: 6
controller:
  name: timed_stopper
faults:
  protective_stop_s: 1.5
metrics: [final_angle_deg, max_angle_deg, stop_time_s]
