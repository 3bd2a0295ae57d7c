format: slipsim-scene-1
name: basics_arm_hold
description: >
  The UR5 holds the 2F-85-like gripper horizontally (tool0 at 0.45, 0.11, 0.35 m, approach +x, fingers closing
  along y) with Training B standing upright between the pads, squeezed with 60 N, while the base turns 15 deg.
seed: 1
duration_s: 2.0
world:
  dt_ms: 1.0
  solver_iterations: 100
  gravity_m_per_s2: [0, 0, -9.81]
  ground: true
arm:
  urdf: assets/robots/ur5/ur5.urdf
  base_xyz_m: [0, 0, 0]
  initial_joints_deg: [0.1324, -80.7350, 120.9511, 139.7840, -90.1324, 90.0]
  target_joints_deg: [15.1324, -80.7350, 120.9511, 139.7840, -90.1324, 90.0]
  control_rate_hz: 125
gripper:
  urdf: assets/robots/robotiq_2f85_tactile/robotiq_2f85_tactile.urdf
  mount_link: tool0
  grip_force_n: 60
objects:
  - urdf: assets/objects/train_b/train_b.urdf
    in_grasp: true
