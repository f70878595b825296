// SPDX-License-Identifier: BSD-3-Clause
// framing.cpp — header plausibility and resynchronisation for damaged ULog files.
#include "framing.hpp"

#include <algorithm>
#include <cstring>

#include "little_endian.hpp"
#include "nrtrack/ulog/messages.hpp"

namespace nrtrack::ulog::detail {

bool is_known_type(uint8_t type) {
  switch (type) {
    case kFlagBits:
    case kFormat:
    case kInfo:
    case kMultiInfo:
    case kParameter:
    case kParameterDefault:
    case kAddSubscription:
    case kRemoveSubscription:
    case kData:
    case kLogging:
    case kLoggingTagged:
    case kSync:
    case kDropout:
      return true;
    default:
      return false;
  }
}

size_t min_payload_size(uint8_t type) {
  switch (type) {
    case kFlagBits:
      return 40;  // compat[8], incompat[8], appended_offsets[3]
    case kFormat:
      return 2;  // "n:"
    case kInfo:
    case kParameter:
      return 4;  // key_len, "t k"
    case kMultiInfo:
      return 5;  // is_continued + the above
    case kParameterDefault:
      return 5;  // default_types + the above
    case kAddSubscription:
      return 4;  // multi_id, msg_id, one name byte
    case kRemoveSubscription:
      return 2;
    case kData:
      return 2;
    case kLogging:
      return 9;  // level, timestamp
    case kLoggingTagged:
      return 11;  // level, tag, timestamp
    case kSync:
      return kSyncMagic.size();
    case kDropout:
      return 2;
    default:
      return 1;
  }
}

bool Framing::sync_magic_at(size_t pos, size_t end) const {
  return end - pos >= kSyncMagic.size() &&
         std::memcmp(file_.data() + pos, kSyncMagic.data(), kSyncMagic.size()) == 0;
}

bool Framing::plausible_header(size_t pos, size_t end) const {
  if (pos > end || end - pos < kMessageHeaderSize) return false;
  const uint8_t* p = file_.data() + pos;
  const size_t size = load_le<uint16_t>(p);
  const uint8_t type = p[2];
  if (!is_known_type(type) || type == kFlagBits) return false;
  if (size < min_payload_size(type) || size > end - pos - kMessageHeaderSize) return false;
  if (type == kData) return subscribed_.test(load_le<uint16_t>(p + kMessageHeaderSize));
  if (type == kSync) return sync_magic_at(pos + kMessageHeaderSize, end);
  return true;
}

size_t Framing::find_sync_magic(size_t from, size_t end) const {
  if (from >= end) return end;
  if (end == cached_end_ && from >= cached_from_ && from <= cached_hit_) return cached_hit_;
  const auto* first = file_.data() + from;
  const auto* last = file_.data() + end;
  const auto* hit = std::search(first, last, kSyncMagic.begin(), kSyncMagic.end());
  const size_t found = hit == last ? end : static_cast<size_t>(hit - file_.data());
  cached_from_ = from;
  cached_hit_ = found;
  cached_end_ = end;
  return found;
}

size_t Framing::find_resume_point(size_t from, size_t end) const {
  // The scan is linear: each position costs at most three header checks, and the sync magic is
  // located once up front rather than compared at every byte.
  const size_t sync = find_sync_magic(from, end);
  for (size_t pos = from; pos < sync; ++pos) {
    if (!plausible_header(pos, end)) continue;
    size_t next = pos;
    bool chained = true;
    for (int i = 0; i < 3; ++i) {
      if (next == end) break;  // a valid run that ends exactly at the section end
      if (!plausible_header(next, end)) {
        chained = false;
        break;
      }
      next += kMessageHeaderSize + load_le<uint16_t>(file_.data() + next);
    }
    if (chained) return pos;
  }
  return sync == end ? end : sync + kSyncMagic.size();
}

}  // namespace nrtrack::ulog::detail
