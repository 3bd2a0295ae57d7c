# Domain randomization spec: the starting point for `collect --randomize` and
# `slipsim randomize-objects` (format: README "Domain randomization"). It covers the paper's
# objects: bottles, cans and tubes 30..70 mm across, 50..300 g, 100..220 mm long.
# Every range is [min, max], drawn uniformly; units are in the key names.
format: slipsim-randomization-1
pool_size: 64                       # distinct generated objects
shapes:                             # relative weights
  cylinder: 1                       # cans, flashlights, shakers
  prism: 0.5                        # regular n-gon section, a flat face on each pad
  bottle: 1                         # body and a narrower neck
  tube: 1                           # hollow cylinder (thick-walled tube)
materials:                          # material presets (contact friction, patch, softness)
  plastic: 2
  metal: 1
  cardboard: 1
  foam: 0.5                         # deformable: a soft skin, a wider patch
object:
  radius_m: [0.015, 0.035]          # half the width across the grasp axis (30..70 mm across)
  length_m: [0.10, 0.22]
  mass_kg: [0.05, 0.30]
  com_offset_m: [-0.01, 0.02]       # COM along the axis from the uniform solid's centroid (contents)
  friction_scale: [0.9, 1.1]        # x the preset's Coulomb coefficient
  patch_scale: [0.85, 1.15]         # x the preset's contact patch (length and width)
  prism_sides: [4, 8]               # even n only
  bottle_neck_radius_ratio: [0.35, 0.6]
  bottle_neck_length_ratio: [0.15, 0.3]
  tube_wall_m: [0.001, 0.004]
demo:
  grasp_offset_m: [-0.002, 0.002]   # grasp position along the object
  tilt_rad: [-0.0087, 0.0087]       # initial in-hand angle (+-0.5 deg)
  friction_scale: [0.99, 1.01]      # this demo's friction relative to the object's
  opening_offset_units: [-1, 1]     # around the object's grid-searched opening (clamped to 0..15)
  baseline_spread_counts: [10, 20]  # per-taxel baseline sigma
  noise_sigma_counts: [4, 6]        # static taxel noise sigma
