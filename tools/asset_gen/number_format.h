#pragma once
// Deterministic number text for generated files: fixed printf precision, never "-0".

#include <Eigen/Core>
#include <string>

namespace slip::asset_gen {

/// printf "%.<decimals>f"; a result that reads as zero is written without a sign.
std::string Fixed(double value, int decimals);

/// Fixed(), then trailing zeros (and a trailing '.') removed: 0.089159, 0, 1.570796326795.
std::string Trimmed(double value, int decimals);

/// printf "%.6e" (7 significant digits), "0" for an exact or signed zero.
std::string Scientific(double value);

/// Three Trimmed() values separated by spaces, as URDF xyz / rpy attributes want.
std::string Triple(const Eigen::Vector3d& v, int decimals);

constexpr int kLengthDecimals = 6;  // [m]: 1 micrometre
constexpr int kAngleDecimals = 12;  // [rad]: pi/2 to 1e-12 so frames agree with DH to 1e-9

}  // namespace slip::asset_gen
