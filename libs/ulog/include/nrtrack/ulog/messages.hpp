// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/ulog/messages.hpp — the messages a Reader hands to its DataHandler, one struct each.
//
// They are views: string_views and spans point into the caller's file buffer and are valid only
// for the duration of the callback, so parsing allocates nothing per message. `offset` is the
// byte offset of the message header in the file.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "nrtrack/ulog/format.hpp"

namespace nrtrack::ulog {

// The 8 bytes that follow a 'S' header: readers that lost their place search for them.
inline constexpr std::array<uint8_t, 8> kSyncMagic{0x2F, 0x73, 0x13, 0x20, 0x25, 0x0C, 0xBB, 0x12};

struct FileHeader {
  uint8_t version = 0;
  uint64_t timestamp_us = 0;  // logging start
};

struct FlagBits {
  uint64_t offset = 0;
  std::array<uint8_t, 8> compat{};
  std::array<uint8_t, 8> incompat{};
  std::array<uint64_t, 3> appended_offsets{};  // as logged; 0 = unused

  bool has_default_parameters() const { return (compat[0] & 0x1) != 0; }
  bool has_appended_data() const { return (incompat[0] & 0x1) != 0; }
};

struct FormatMessage {
  uint64_t offset = 0;
  std::string_view text;        // "name:type field;..."
  const MessageFormat& format;  // parsed text
};

// The key/value part shared by info, multi-info, parameter and parameter-default messages.
struct KeyedValue {
  std::string_view type_name;      // "int32_t", "char[12]", "float"
  std::string_view key;            // "sys_name", "MC_ROLL_P"
  std::span<const uint8_t> value;  // raw little-endian bytes
};

struct InfoMessage {
  uint64_t offset = 0;
  KeyedValue entry;
};

struct MultiInfoMessage {
  uint64_t offset = 0;
  bool is_continued = false;  // appends to the previous value list of the same key
  KeyedValue entry;
};

struct ParameterMessage {
  uint64_t offset = 0;
  KeyedValue entry;
};

struct ParameterDefaultMessage {
  uint64_t offset = 0;
  uint8_t default_types = 0;  // bit 0: system-wide default, bit 1: current configuration's
  KeyedValue entry;
};

struct AddSubscriptionMessage {
  uint64_t offset = 0;
  uint8_t multi_id = 0;
  uint16_t msg_id = 0;
  std::string_view message_name;  // a format name
};

struct RemoveSubscriptionMessage {
  uint64_t offset = 0;
  uint16_t msg_id = 0;
};

struct DataMessage {
  uint64_t offset = 0;
  uint16_t msg_id = 0;
  std::span<const uint8_t> payload;  // the sample, msg_id excluded
};

// 'L' (plain) and 'C' (tagged) messages.
struct LoggedStringMessage {
  uint64_t offset = 0;
  uint8_t level = 0;  // ASCII '0' (emergency) .. '7' (debug)
  bool tagged = false;
  uint16_t tag = 0;
  uint64_t timestamp_us = 0;
  std::string_view text;
};

struct DropoutMessage {
  uint64_t offset = 0;
  uint16_t duration_ms = 0;
};

struct SyncMessage {
  uint64_t offset = 0;
};

}  // namespace nrtrack::ulog
