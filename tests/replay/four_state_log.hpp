// SPDX-License-Identifier: BSD-3-Clause
// four_state_log.hpp — a simulated quadrotor log cut to what the paper's quadrotor loggers hold:
// t, x, y, z, yaw and the commands (replay's twin and identify's tests fit the states it lacks).
#pragma once

#include "../cli/run_command.hpp"

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

// Writes `four` from nrtrack's own quadrotor log `full`: t, x, y, z, yaw, then the inputs and the
// rest. A micrometre of alternating jitter on x keeps the rows at rest from reading as held
// samples, as a real sensor's noise does.
inline void write_four_state_log(const std::string& full, const std::string& four) {
  std::ifstream in(full);
  std::string text, line;
  int row = 0;
  while (std::getline(in, line)) {
    if (line.rfind("# nx:", 0) == 0) line = "# nx: 4";
    else if (line.rfind("# output_state:", 0) == 0) line = "# output_state: 0,1,2,3";
    if (!line.empty() && line[0] != '#') {
      std::vector<std::string> c;
      std::stringstream ss(line);
      for (std::string v; std::getline(ss, v, ',');) c.push_back(v);
      if (c[0] != "t") c[1] = std::to_string(std::stod(c[1]) + (row++ % 2 ? 1e-6 : -1e-6));
      line = c[0] + "," + c[1] + "," + c[2] + "," + c[3] + "," + c[9];
      for (size_t i = 10; i < c.size(); ++i) line += "," + c[i];
    }
    text += line + "\n";
  }
  write_text(four, text);
}
