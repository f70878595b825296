// SPDX-License-Identifier: BSD-3-Clause
// integral_cbf.cpp — see integral_cbf.hpp.
#include "integral_cbf.hpp"

namespace nrtrack::nr {

bool IntegralCbf::correct(const double* u, const ChannelVector& phi, ChannelVector& v) const {
  nrtrack_nr_core_setup c{};
  c.nu = static_cast<int>(phi.size());
  c.cbf = 1;
  c.cbf_both_bounds = s_.both_bounds ? 1 : 0;
  c.cbf_lower = s_.lower.data();
  c.cbf_upper = s_.upper.data();
  c.cbf_gamma = s_.gamma.data();
  c.cbf_switch = s_.switch_value.data();
  v.resize(c.nu);
  return nrtrack_nr_core_barrier(&c, u, phi.data(), v.data()) != 0;
}

}  // namespace nrtrack::nr
