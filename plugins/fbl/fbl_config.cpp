// SPDX-License-Identifier: BSD-3-Clause
// fbl_config.cpp — typed view of the fbl parameters, plus the checks the schema cannot express.
#include "fbl_config.hpp"

#include "fbl_schema.hpp"

#include <cstdio>

namespace nrtrack::fbl {

FblConfig read_config(const sdk::Params& p) {
  FblConfig c = schema::kTable.read(p);
  check_config(c);
  return c;
}

void check_config(const FblConfig& c) {
  if (!(c.rate_hz > 0.0)) throw sdk::ParamError("rate_hz", "rate_hz must be positive");
  if (!(c.cbf_gamma > 0.0)) throw sdk::ParamError("cbf_gamma", "cbf_gamma must be positive");
  if (!(c.roll_limit > 0.0) || !(c.pitch_limit > 0.0))
    throw sdk::ParamError("roll_limit_rad", "the roll and pitch limits must be positive");
  if (!(c.slack_weight > 0.0))
    throw sdk::ParamError("slack_weight", "slack_weight must be positive");
  // An empty box would make even the relaxed QP infeasible, so refuse it up front rather than
  // fail at the first tick.
  if (!c.input_box) return;
  for (int i = 0; i < kOutputs; ++i)
    if (!(c.input_lower[i] <= c.input_upper[i])) {
      char message[96];
      std::snprintf(message, sizeof message,
                    "input_lower[%d] exceeds input_upper[%d]: the input box is empty", i, i);
      throw sdk::ParamError("input_lower", message);
    }
}

}  // namespace nrtrack::fbl
