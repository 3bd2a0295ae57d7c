#include "engine/tactile/taxel_layout.h"

#include <stdexcept>

namespace slip {

TaxelLayout MakeGridLayout(int rows, int cols, double pitch_x, double pitch_y) {
  if (rows < 1 || cols < 1 || rows * cols != kTaxelsPerPad)
    throw std::invalid_argument("taxel grid must have rows * cols == 28");
  if (!(pitch_x > 0.0) || !(pitch_y > 0.0)) throw std::invalid_argument("taxel pitch must be > 0");
  TaxelLayout layout;
  layout.rows = rows;
  layout.cols = cols;
  // centred grid: the middle of the grid is the pad origin
  const double x0 = 0.5 * (cols - 1) * pitch_x;
  const double y0 = 0.5 * (rows - 1) * pitch_y;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) layout.centre[layout.Index(r, c)] = {c * pitch_x - x0, r * pitch_y - y0};
  return layout;
}

TaxelLayout RobotiqTaxelLayout() { return MakeGridLayout(7, 4, 0.022 / 4.0, 0.0375 / 7.0); }

}  // namespace slip
