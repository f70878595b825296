// SPDX-License-Identifier: BSD-3-Clause
// no_allocation_test.cpp — sample() runs inside the control loop: it must never allocate.
#include "allocation_counter.hpp"

#include <nrtrack/trajectory/trajectory.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

namespace nrtrack::trajectory {
namespace {

TEST(NoAllocation, SampleNeverAllocates) {
  std::vector<std::unique_ptr<Trajectory>> all;
  for (const Info& info : list()) {
    all.push_back(make(info.set, info.name));
    Options o;
    o.speed = 2.0;
    all.push_back(make(info.set, info.name, o));
  }
  const auto dir = std::filesystem::temp_directory_path();
  const std::string yaml = (dir / ("nrtrack_noalloc_" + std::to_string(::getpid()) + ".yaml")).string();
  const std::string csv = (dir / ("nrtrack_noalloc_" + std::to_string(::getpid()) + ".csv")).string();
  std::ofstream(yaml) << "interpolation: cubic\nwaypoints:\n"
                         "  - {t: 0, x: 0, y: 0, z: -1, yaw: 0}\n"
                         "  - {t: 1, x: 1, y: 0, z: -1, yaw: 0}\n"
                         "  - {t: 3, x: 1, y: 1, z: -1, yaw: 1}\n";
  std::ofstream(csv) << "t,x,y,z,yaw\n0,0,0,-1,0\n1,1,0,-1,0\n3,1,1,-1,1\n";
  all.push_back(load_file(yaml));
  all.push_back(load_file(csv));
  std::filesystem::remove(yaml);
  std::filesystem::remove(csv);

  double r[4], v[4], a[4], sum = 0.0;
  allocation_counter::Window window;
  for (const auto& tr : all) {
    const double end = tr->duration() + 1.0;
    for (double t = -1.0; t < end; t += 0.01) {
      tr->sample(t, r, v, a);
      tr->sample(t, r, nullptr, nullptr);
      sum += r[0] + v[1] + a[2];
    }
  }
  EXPECT_EQ(window.close(), 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace nrtrack::trajectory
