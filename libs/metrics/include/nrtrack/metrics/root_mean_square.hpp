// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/metrics/root_mean_square.hpp — sqrt(mean of squares) without overflow or underflow.
//
// Every RMSE of nrtrack accumulates here: the squares are summed relative to the largest
// magnitude seen so far (as BLAS's nrm2 does), so a cell of 1e200 gives 1e200-sized figures
// instead of inf, and tiny errors keep their digits.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

namespace nrtrack::metrics {

class RootMeanSquare {
 public:
  // Adds e^2 to the sum (call once per component of a vector error; count() is set by next_sample).
  void add(double e) {
    const double a = std::fabs(e);
    if (a == 0) return;
    if (a > scale_) {
      ssq_ = 1.0 + ssq_ * (scale_ / a) * (scale_ / a);
      scale_ = a;
    } else {
      ssq_ += (a / scale_) * (a / scale_);
    }
  }
  // Ends one sample (a row): the mean divides by the number of samples.
  void next_sample() { ++samples_; }
  size_t samples() const { return samples_; }
  // NaN (no figure) when no sample was taken.
  double value() const {
    if (samples_ == 0) return std::numeric_limits<double>::quiet_NaN();
    return scale_ * std::sqrt(ssq_ / static_cast<double>(samples_));
  }

 private:
  double scale_ = 0, ssq_ = 0;
  size_t samples_ = 0;
};

}  // namespace nrtrack::metrics
