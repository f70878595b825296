// integral_cbf.cpp — see integral_cbf.hpp.
#include "integral_cbf.hpp"

#include <algorithm>

namespace nrtrack::nr {

bool IntegralCbf::correct(const double* u, const ChannelVector& phi, ChannelVector& v) const {
  const int n = static_cast<int>(phi.size());
  v.setZero(n);
  bool active = false;
  for (int i = 0; i < n; ++i) {
    const double upper_room = s_.gamma(i) * (s_.upper(i) - u[i]) - phi(i);  // < 0: too fast up
    const double lower_room = s_.gamma(i) * (s_.lower(i) - u[i]) - phi(i);  // > 0: too fast down
    if (s_.both_bounds) {
      v(i) = std::min(0.0, upper_room) + std::max(0.0, lower_room);
    } else if (u[i] >= s_.switch_value(i)) {
      v(i) = std::min(0.0, upper_room);
    } else {
      v(i) = std::max(0.0, lower_room);
    }
    active = active || v(i) != 0.0;
  }
  return active;
}

}  // namespace nrtrack::nr
