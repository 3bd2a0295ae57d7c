# Robotiq tactile fingertip (TSF-85 lineage, as on the 2F-85 of Stepputtis et al. 2018), emulated by
# engine/tactile (LoadTactileSettings). Both pads use this file. Keys without a unit suffix are SI.
# Every section but `layout` is optional; a missing key takes the built-in default, and the values
# below are those defaults (a unit test keeps them equal).
format: slipsim-tactile-1
name: robotiq_tactile_4x7
description: 4 x 7 static taxels and one dynamic channel per finger, 22 x 37.5 mm pad

# Pad frame: origin at the centre of the contact surface, +z = pad normal into the object, +x along the
# 22 mm width, +y along the 37.5 mm length (toward the fingertip). Taxel index = row * cols + col, row 0
# at -y, col 0 at -x; the grid is centred on the origin. Instead of pitch_mm, centres_mm may list the
# rows * cols centres as [x, y] pairs in index order.
layout:
  rows: 7                                  # along +y
  cols: 4                                  # along +x
  pitch_mm: [5.5, 5.357142857142857]       # [x, y] = 22 / 4, 37.5 / 7

# Indentation delta of the elastomer from the pad's normal force F:
#   hertz:  delta = (F / stiffness)^(2/3), stiffness [N/m^1.5]  (1e6: 0.1 mm at 1 N, 1.17 mm at 40 N)
#   linear: delta = F / stiffness,         stiffness [N/m]
# (1e6 matches the pads' Bullet contact stiffness of 3e4 N/m near 40 N: 1.17 vs 1.33 mm.)
# A taxel is pressed by w = max(0, delta - (gap - min_gap)); crosstalk: each taxel takes the weighted
# mean of its 3x3 neighbourhood (spread_kernel row-major, rows along y, centre = the taxel itself, cells
# outside the grid left out); the pad's taxel forces then sum to F. The pad reads no contact unless the
# closest gap is within delta + contact_reach_mm (the elastomer loads taxels beside the touching point).
elastomer:
  model: hertz
  stiffness: 1.0e6
  contact_reach_mm: 1
  spread_kernel: [0.03, 0.10, 0.03,
                  0.10, 1.00, 0.10,
                  0.03, 0.10, 0.03]

# Static counts per taxel: round(baseline + gain * force + noise), saturated to uint16 [0, 65535].
# baseline_spread_counts is the sigma of a fixed per-taxel offset drawn from the seed at reset.
static:
  baseline_counts: 1000
  baseline_spread_counts: 0
  gain_counts_per_n: 100
  noise_sigma_counts: 5

# Dynamic channel, one int16 sample per input:
#   force_gain * highpass(F, force_highpass_hz)
#   + slip_gain * sqrt(|v_slip|^2 + (|w_spin| * patch_radius)^2) * texture + white noise,
# texture = unit-RMS Gaussian noise band-passed to texture_band_hz (stick-slip vibration); the slip
# term is off without force. A frame carries the sample of largest magnitude since the previous one.
dynamic:
  force_highpass_hz: 10
  force_gain_counts_per_n: 200
  slip_gain_counts_per_m_per_s: 20000
  patch_radius_mm: 8
  texture_band_hz: [50, 400]
  noise_sigma_counts: 3

# Frames for the DPM at frame_rate_hz; the static arrays refresh at static_refresh_hz with a zero-order
# hold (the real sensor: 60 Hz); input_rate_hz is the rate the simulator steps the sensor (physics).
timing:
  frame_rate_hz: 100
  static_refresh_hz: 100
  input_rate_hz: 1000
