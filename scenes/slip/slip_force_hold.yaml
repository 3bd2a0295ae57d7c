format: slipsim-scene-1
name: slip_force_hold
description: >
  Training B held in force mode at 1.0 N per pad (no register opening): the slope starts a slip that
  turns it past 180 deg, a quick check of the pivot model against `slipsim slip --grip-force-n`.
seed: 1
slip:
  object: train_b
  grip_force_n: 1.0
  seconds: 4
