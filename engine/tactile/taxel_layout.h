#pragma once
// Where the taxels of one pad sit, in the pad frame.

#include <Eigen/Core>
#include <array>

#include "engine/core/tactile_frame.h"

namespace slip {

/// Taxel centres of one pad in the pad frame (z = 0 on the contact surface). Index = row * cols + col;
/// row 0 at -y (rows run along the 37.5 mm length), col 0 at -x (columns along the 22 mm width).
struct TaxelLayout {
  int rows = 0;                                           ///< along pad +y
  int cols = 0;                                           ///< along pad +x
  std::array<Eigen::Vector2d, kTaxelsPerPad> centre{};    ///< [m] (x, y) of each taxel centre

  int Index(int row, int col) const { return row * cols + col; }
};

/// A regular grid centred on the pad origin: x = (col - (cols-1)/2) * pitch_x, y = (row - (rows-1)/2) *
/// pitch_y. Throws std::invalid_argument unless rows * cols == 28 and both pitches are > 0 [m].
TaxelLayout MakeGridLayout(int rows, int cols, double pitch_x, double pitch_y);

/// The Robotiq fingertip: 7 rows x 4 columns over 22 x 37.5 mm, pitch 5.5 mm (x) by 37.5/7 mm (y).
TaxelLayout RobotiqTaxelLayout();

}  // namespace slip
