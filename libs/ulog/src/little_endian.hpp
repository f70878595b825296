// SPDX-License-Identifier: BSD-3-Clause
// little_endian.hpp (private) — loads of little-endian scalars from unaligned bytes.
//
// memcpy into a local is the defined way to reinterpret bytes (no aliasing or alignment UB) and
// compiles to a single load; big-endian hosts swap afterwards.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace nrtrack::ulog::detail {

template <class T>
T load_le(const uint8_t* p) {
  static_assert(std::is_trivially_copyable_v<T>);
  if constexpr (std::endian::native == std::endian::little || sizeof(T) == 1) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    return v;
  } else {
    uint8_t swapped[sizeof(T)];
    for (size_t i = 0; i < sizeof(T); ++i) swapped[i] = p[sizeof(T) - 1 - i];
    T v;
    std::memcpy(&v, swapped, sizeof(T));
    return v;
  }
}

}  // namespace nrtrack::ulog::detail
