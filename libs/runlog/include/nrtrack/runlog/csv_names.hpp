// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/runlog/csv_names.hpp — the fixed parts of the nrtrack CSV layout, shared by writer and reader.
#pragma once

namespace nrtrack::runlog {

inline constexpr const char* kFormatTag = "nrtrack-log 1";
inline constexpr const char* kTimeColumn = "t";
inline constexpr const char* kTrailingColumns[] = {"x_ref", "y_ref", "z_ref", "yaw_ref",
                                                   "solve_ns", "flags"};
inline constexpr int kTrailingCount = 6;

}  // namespace nrtrack::runlog
