// SPDX-License-Identifier: BSD-3-Clause
// framing.hpp (private) — where ULog messages start: header checks and resynchronisation.
//
// Every message starts with a 3-byte header (uint16 payload size, uint8 type). After damage the
// reader must find the next real header in bytes that may be anything; this decides which
// positions to trust.
#pragma once

#include <bitset>
#include <cstdint>
#include <span>

namespace nrtrack::ulog::detail {

inline constexpr size_t kMessageHeaderSize = 3;

// Message types of the specification.
enum MessageType : uint8_t {
  kFlagBits = 'B',
  kFormat = 'F',
  kInfo = 'I',
  kMultiInfo = 'M',
  kParameter = 'P',
  kParameterDefault = 'Q',
  kAddSubscription = 'A',
  kRemoveSubscription = 'R',
  kData = 'D',
  kLogging = 'L',
  kLoggingTagged = 'C',
  kSync = 'S',
  kDropout = 'O',
};

bool is_known_type(uint8_t type);
// Smallest payload a message of a known type can have.
size_t min_payload_size(uint8_t type);

// Unknown types with a larger payload than this are taken as corruption, not as a newer
// logger's message to skip (the limit pyulog uses).
inline constexpr size_t kMaxUnknownPayload = 10000;

class Framing {
 public:
  using MsgIdSet = std::bitset<65536>;

  Framing(std::span<const uint8_t> file, const MsgIdSet& subscribed)
      : file_(file), subscribed_(subscribed) {}

  // A header at `pos` that a writer could have produced: known type (not flag bits, which only
  // follow the file header), payload large enough for the type and ending by `end`, data for a
  // subscribed msg_id, sync with the magic.
  bool plausible_header(size_t pos, size_t end) const;

  // Where to resume after damage found at or before `from`, searching [from, end): the first
  // sync magic (resume after it) or the first header followed by two more plausible headers (or
  // by `end`), whichever comes first. `end` when there is none.
  size_t find_resume_point(size_t from, size_t end) const;

  // Offset of the sync magic inside [from, end), or `end`.
  size_t find_sync_magic(size_t from, size_t end) const;

 private:
  bool sync_magic_at(size_t pos, size_t end) const;
  std::span<const uint8_t> file_;
  const MsgIdSet& subscribed_;
  // The last search: no magic in [from, hit) below `end`. A later search from inside that range
  // has the same answer, which keeps many recoveries in a file without syncs linear overall.
  mutable size_t cached_from_ = 1, cached_hit_ = 0, cached_end_ = 0;
};

}  // namespace nrtrack::ulog::detail
