#pragma once
// Parameters of the tactile fingertip model. The defaults are the Robotiq 4x7 fingertip as written in
// assets/sensors/robotiq_tactile_4x7.yaml (a test keeps the two equal).

#include <array>

#include "engine/tactile/taxel_layout.h"

namespace slip {

/// How the pad's elastomer indentation delta grows with the pad's normal force F.
enum class IndentationModel {
  kHertz,   ///< delta = (F / stiffness)^(2/3), stiffness in [N/m^1.5]
  kLinear,  ///< delta = F / stiffness, stiffness in [N/m]
};

/// Elastomer: indentation, and the spread of pressure to neighbouring taxels.
struct ElastomerSettings {
  IndentationModel model = IndentationModel::kHertz;
  /// [N/m^1.5] (hertz) or [N/m] (linear), > 0. Default 1e6 N/m^1.5: delta = 0.1 mm at 1 N, 0.46 mm at
  /// 10 N, 1.17 mm at 40 N (a silicone pad a few mm thick on a 16 mm radius object).
  double stiffness = 1.0e6;
  /// [m] >= 0: the pad reads a contact only when the object's closest surface point lies within
  /// delta + contact_reach of a taxel centre. The reach stands for the elastomer carrying load to taxels
  /// beside the touching point (a cylinder between two columns still loads both); 1 mm ~ its thickness.
  double contact_reach = 0.001;
  /// 3x3 crosstalk weights [-], row-major with rows along pad y: element (dr + 1) * 3 + (dc + 1) is the
  /// weight of the neighbour at (row + dr, col + dc) in a taxel's weighted mean (neighbours outside the
  /// grid are left out, so a uniform pressure stays uniform). All >= 0, centre > 0.
  std::array<double, 9> spread_kernel = {0.03, 0.10, 0.03,  //
                                         0.10, 1.00, 0.10,  //
                                         0.03, 0.10, 0.03};
};

/// Static array: force per taxel -> raw uint16 counts.
struct StaticCountSettings {
  double baseline = 1000.0;        ///< [counts] raw value of an unloaded taxel, in [0, 65535]
  double baseline_spread = 0.0;    ///< [counts] sigma of a per-taxel offset drawn at Reset, >= 0
  double gain = 100.0;             ///< [counts/N] per taxel, > 0
  double noise_sigma = 5.0;        ///< [counts] Gaussian noise per taxel and refresh, >= 0
};

/// Dynamic channel (1 kHz): d = force_gain * highpass(F) + slip_gain * v_slip * texture + noise, with
/// v_slip = sqrt(|slip_velocity|^2 + (|spin_velocity| * patch_radius)^2) and texture a unit-RMS
/// band-limited Gaussian; the slip term is gated off while F == 0.
struct DynamicSettings {
  double force_highpass_hz = 10.0;          ///< [Hz] first-order high-pass cut-off on the normal force, > 0
  double force_gain = 200.0;                ///< [counts/N] >= 0
  double slip_gain = 20000.0;               ///< [counts/(m/s)] RMS counts per slip speed, >= 0
  double patch_radius = 0.008;              ///< [m] lever arm that turns spin into slip speed, >= 0
  double texture_low_hz = 50.0;             ///< [Hz] lower edge of the stick-slip texture band, > 0
  double texture_high_hz = 400.0;           ///< [Hz] upper edge, > texture_low_hz
  double noise_sigma = 3.0;                 ///< [counts] white Gaussian noise per sample, >= 0
};

/// The whole fingertip model (both pads use the same settings).
struct TactileSettings {
  TaxelLayout layout = RobotiqTaxelLayout();
  ElastomerSettings elastomer;
  StaticCountSettings counts;
  DynamicSettings dynamic;
  double frame_rate_hz = 100.0;         ///< [Hz] frames for the DPM (one step = 10 ms)
  double static_refresh_hz = 100.0;     ///< [Hz] static array refresh, zero-order hold between (real: 60)
  double input_rate_hz = 1000.0;        ///< [Hz] rate Step is called at (the physics rate)
};

/// Throws std::invalid_argument naming the first setting out of range (ranges as documented above;
/// frame_rate_hz and static_refresh_hz at most input_rate_hz).
void CheckTactileSettings(const TactileSettings& settings);

}  // namespace slip
