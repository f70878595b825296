// SPDX-License-Identifier: BSD-3-Clause
// reader.cpp — the ULog message loop: file header, flag bits, sections, dispatch, recovery.
#include "nrtrack/ulog/reader.hpp"

#include <cstring>
#include <optional>
#include <string>

#include "framing.hpp"
#include "little_endian.hpp"

namespace nrtrack::ulog {
namespace {

using detail::Framing;
using detail::kMessageHeaderSize;
using detail::load_le;
namespace type = detail;

constexpr uint8_t kFileMagic[7] = {0x55, 0x4c, 0x6f, 0x67, 0x01, 0x12, 0x35};
constexpr size_t kFileHeaderSize = 16;

// Why a message was not handed on.
struct Problem {
  ErrorKind kind;
  std::string detail;
};

// Text from the file for an error message: binary garbage shown as '?', long text cut.
std::string printable(std::string_view text) {
  std::string out;
  for (char c : text.substr(0, 64)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  if (text.size() > 64) out += "...";
  return out;
}

std::string type_text(uint8_t t) {
  std::string out = "0x";
  static constexpr char kHex[] = "0123456789abcdef";
  out += kHex[t >> 4];
  out += kHex[t & 0xF];
  if (t >= 0x20 && t < 0x7f) out += std::string(" '") + static_cast<char>(t) + "'";
  return out;
}

// One pass over one file image. Section boundaries come from the flag bits' appended offsets:
// a logger that crashed mid-message and later appended data (e.g. a hardfault dump) leaves a
// cut message before each offset, so no message may run across one.
class Parse {
 public:
  Parse(std::span<const uint8_t> file, DataHandler& handler, const std::string& source)
      : file_(file), handler_(handler), source_(source), framing_(file, subscribed_) {}

  ParseSummary run() {
    summary_.file_bytes = file_.size();
    read_file_header();
    size_t pos = kFileHeaderSize;
    const std::vector<size_t> boundaries = read_flag_bits(pos);
    for (size_t i = 0; i <= boundaries.size(); ++i) {
      const size_t end = i < boundaries.size() ? boundaries[i] : file_.size();
      if (i > 0) ++summary_.appended_sections;
      parse_section(pos, end);
      pos = end;
    }
    enter_data_section();  // a log with no data section still completes its header
    return summary_;
  }

 private:
  [[noreturn]] void fatal(uint64_t offset, ErrorKind kind, const std::string& detail) {
    handler_.on_error(ParseError{offset, file_.size(), kind, detail});
    throw UlogError(source_, offset, kind, detail);
  }

  void report(uint64_t offset, uint64_t resume, ErrorKind kind, std::string detail) {
    ++summary_.errors;
    handler_.on_error(ParseError{offset, resume, kind, std::move(detail)});
  }

  void read_file_header() {
    if (file_.size() < kFileHeaderSize)
      fatal(0, ErrorKind::TruncatedHeader,
            file_.empty() ? "file is empty, not a ULog file"
                          : "file header cut short: " + std::to_string(file_.size()) +
                                " bytes, a ULog header has 16");
    if (std::memcmp(file_.data(), kFileMagic, sizeof kFileMagic) != 0)
      fatal(0, ErrorKind::BadMagic, "bad file magic, not a ULog file");
    FileHeader header;
    header.version = file_[7];
    header.timestamp_us = load_le<uint64_t>(file_.data() + 8);
    handler_.on_file_header(header);
    if (header.version > 1)
      report(7, 8, ErrorKind::UnknownVersion,
             "file version " + std::to_string(header.version) + " is newer than 1; reading anyway");
  }

  // Reads the optional flag-bits message at `pos` and returns the valid appended offsets.
  std::vector<size_t> read_flag_bits(size_t& pos) {
    std::vector<size_t> boundaries;
    if (file_.size() < pos + kMessageHeaderSize || file_[pos + 2] != type::kFlagBits)
      return boundaries;
    const size_t size = load_le<uint16_t>(file_.data() + pos);
    if (size < type::min_payload_size(type::kFlagBits))
      fatal(pos, ErrorKind::TruncatedHeader,
            "flag-bits message has " + std::to_string(size) + " payload bytes, needs 40");
    if (file_.size() - pos - kMessageHeaderSize < size)
      fatal(pos, ErrorKind::TruncatedHeader,
            "flag-bits message cut short by the end of the file at byte " +
                std::to_string(file_.size()));
    const uint8_t* p = file_.data() + pos + kMessageHeaderSize;
    FlagBits flags;
    flags.offset = pos;
    std::memcpy(flags.compat.data(), p, 8);
    std::memcpy(flags.incompat.data(), p + 8, 8);
    for (size_t i = 0; i < 3; ++i) flags.appended_offsets[i] = load_le<uint64_t>(p + 16 + 8 * i);
    // Bit 0 of incompat[0] (appended data) is the only incompatible flag the format defines.
    bool unknown = (flags.incompat[0] & ~0x1) != 0;
    for (size_t i = 1; i < 8; ++i) unknown = unknown || flags.incompat[i] != 0;
    if (unknown) fatal(pos, ErrorKind::UnsupportedIncompatFlags, "unknown incompatible flag set");
    handler_.on_flag_bits(flags);
    ++summary_.messages;
    const size_t flags_offset = pos;
    pos += kMessageHeaderSize + size;
    if (flags.has_appended_data()) {
      size_t previous = pos;
      for (uint64_t offset : flags.appended_offsets) {
        if (offset == 0) continue;
        if (offset < previous || offset > file_.size()) {
          report(flags_offset, pos, ErrorKind::BadAppendedOffset,
                 "appended-data offset " + std::to_string(offset) +
                     " is outside the file or before the previous section; ignored");
          continue;
        }
        boundaries.push_back(static_cast<size_t>(offset));
        previous = static_cast<size_t>(offset);
      }
    }
    return boundaries;
  }

  // Reports damage found at `pos` and returns where reading resumes.
  size_t resync(size_t pos, size_t end, ErrorKind kind, std::string detail) {
    const size_t resume = framing_.find_resume_point(pos + 1, end);
    summary_.bytes_skipped += resume - pos;
    report(pos, resume, kind, std::move(detail));
    return resume;
  }

  void parse_section(size_t pos, size_t end) {
    const std::string where = end == file_.size() ? "the end of the file"
                                                  : "appended data at byte " + std::to_string(end);
    while (pos < end) {
      if (end - pos < kMessageHeaderSize) {
        summary_.bytes_skipped += end - pos;
        report(pos, end, ErrorKind::TruncatedMessage,
               std::to_string(end - pos) + " bytes before " + where + ", too few for a message");
        return;
      }
      const uint8_t* p = file_.data() + pos;
      const size_t size = load_le<uint16_t>(p);
      const uint8_t msg_type = p[2];
      const size_t msg_end = pos + kMessageHeaderSize + size;
      if (msg_type == 0 || size == 0) {
        pos = resync(
            pos, end, ErrorKind::CorruptHeader,
            "message header of type " + type_text(msg_type) + " with size " + std::to_string(size));
        continue;
      }
      if (!type::is_known_type(msg_type)) {
        // A newer logger may write types this reader does not know: skip one when it is framed
        // like a message (reasonable size, a valid header after it); otherwise it is damage.
        if (size <= type::kMaxUnknownPayload && msg_end <= end &&
            (msg_end == end || framing_.plausible_header(msg_end, end))) {
          report(pos, msg_end, ErrorKind::UnknownMessageType,
                 "unknown message type " + type_text(msg_type) + ", " + std::to_string(size) +
                     " bytes skipped");
          pos = msg_end;
        } else {
          pos = resync(pos, end, ErrorKind::CorruptHeader,
                       "message header of unknown type " + type_text(msg_type) + " with size " +
                           std::to_string(size));
        }
        continue;
      }
      if (msg_end > end) {
        pos = resync(pos, end, ErrorKind::TruncatedMessage,
                     "message of type " + type_text(msg_type) + " and " + std::to_string(size) +
                         " bytes runs past " + where);
        continue;
      }
      std::optional<Problem> problem;
      if (size < type::min_payload_size(msg_type)) {
        problem = Problem{ErrorKind::MalformedMessage, "message of type " + type_text(msg_type) +
                                                           " with only " + std::to_string(size) +
                                                           " payload bytes"};
      } else {
        problem = dispatch(msg_type, pos, std::span<const uint8_t>(p + kMessageHeaderSize, size));
      }
      if (!problem) {
        ++summary_.messages;
        pos = msg_end;
      } else if (msg_end == end || framing_.plausible_header(msg_end, end)) {
        // The message is bad but its frame is intact: skip just this one.
        report(pos, msg_end, problem->kind, std::move(problem->detail));
        pos = msg_end;
      } else {
        pos = resync(pos, end, problem->kind, std::move(problem->detail));
      }
    }
  }

  void enter_data_section() {
    if (header_complete_) return;
    header_complete_ = true;
    handler_.on_header_complete();
  }

  static std::string_view text_of(std::span<const uint8_t> bytes) {
    return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
  }

  // The "<key_len><type name><value>" layout of info and parameter messages.
  static std::optional<Problem> parse_keyed(std::span<const uint8_t> payload, KeyedValue& out) {
    const size_t key_len = payload[0];
    if (key_len + 1 > payload.size())
      return Problem{ErrorKind::MalformedMessage,
                     "key length " + std::to_string(key_len) + " runs past the message"};
    const std::string_view key = text_of(payload.subspan(1, key_len));
    const size_t space = key.find(' ');
    if (space == std::string_view::npos || space == 0 || space + 1 == key.size())
      return Problem{ErrorKind::MalformedMessage,
                     "key '" + printable(key) + "' is not 'type name'"};
    out.type_name = key.substr(0, space);
    out.key = key.substr(space + 1);
    out.value = payload.subspan(1 + key_len);
    const auto spec = parse_type_spec(out.type_name);
    if (!spec)
      return Problem{ErrorKind::MalformedMessage,
                     "key '" + printable(key) + "' has a malformed type"};
    // Strings may be shorter than declared; numbers must have exactly their size.
    if (spec->basic && *spec->basic != BasicType::Char &&
        out.value.size() != basic_type_size(*spec->basic) * spec->count)
      return Problem{ErrorKind::MalformedMessage, "value of '" + printable(key) + "' has " +
                                                      std::to_string(out.value.size()) + " bytes"};
    return std::nullopt;
  }

  std::optional<Problem> dispatch(uint8_t msg_type, size_t offset,
                                  std::span<const uint8_t> payload) {
    switch (msg_type) {
      case type::kFormat: {
        if (header_complete_)
          return Problem{ErrorKind::UnexpectedMessage, "format message after the definitions"};
        std::string why;
        const auto format = parse_format(text_of(payload), &why);
        if (!format) return Problem{ErrorKind::MalformedMessage, "format: " + why};
        handler_.on_format(FormatMessage{offset, text_of(payload), *format});
        return std::nullopt;
      }
      case type::kInfo: {
        InfoMessage message{offset, {}};
        if (auto problem = parse_keyed(payload, message.entry)) return problem;
        handler_.on_info(message);
        return std::nullopt;
      }
      case type::kMultiInfo: {
        MultiInfoMessage message{offset, payload[0] != 0, {}};
        if (auto problem = parse_keyed(payload.subspan(1), message.entry)) return problem;
        handler_.on_multi_info(message);
        return std::nullopt;
      }
      case type::kParameter: {
        ParameterMessage message{offset, {}};
        if (auto problem = parse_keyed(payload, message.entry)) return problem;
        handler_.on_parameter(message);
        return std::nullopt;
      }
      case type::kParameterDefault: {
        ParameterDefaultMessage message{offset, payload[0], {}};
        if (auto problem = parse_keyed(payload.subspan(1), message.entry)) return problem;
        handler_.on_parameter_default(message);
        return std::nullopt;
      }
      case type::kAddSubscription: {
        enter_data_section();
        AddSubscriptionMessage message{offset, payload[0], load_le<uint16_t>(payload.data() + 1),
                                       text_of(payload.subspan(3))};
        subscribed_.set(message.msg_id);
        handler_.on_add_subscription(message);
        return std::nullopt;
      }
      case type::kRemoveSubscription: {
        const uint16_t msg_id = load_le<uint16_t>(payload.data());
        if (!subscribed_.test(msg_id))
          return Problem{
              ErrorKind::UnknownSubscription,
              "removal of msg_id " + std::to_string(msg_id) + ", which is not subscribed"};
        subscribed_.reset(msg_id);
        handler_.on_remove_subscription(RemoveSubscriptionMessage{offset, msg_id});
        return std::nullopt;
      }
      case type::kData: {
        const uint16_t msg_id = load_le<uint16_t>(payload.data());
        if (!subscribed_.test(msg_id))
          return Problem{ErrorKind::UnknownSubscription,
                         "data for msg_id " + std::to_string(msg_id) + ", which is not subscribed"};
        handler_.on_data(DataMessage{offset, msg_id, payload.subspan(2)});
        return std::nullopt;
      }
      case type::kLogging: {
        enter_data_section();
        handler_.on_logged_string(LoggedStringMessage{offset, payload[0], false, 0,
                                                      load_le<uint64_t>(payload.data() + 1),
                                                      text_of(payload.subspan(9))});
        return std::nullopt;
      }
      case type::kLoggingTagged: {
        enter_data_section();
        handler_.on_logged_string(LoggedStringMessage{
            offset, payload[0], true, load_le<uint16_t>(payload.data() + 1),
            load_le<uint64_t>(payload.data() + 3), text_of(payload.subspan(11))});
        return std::nullopt;
      }
      case type::kSync: {
        if (std::memcmp(payload.data(), kSyncMagic.data(), kSyncMagic.size()) != 0)
          return Problem{ErrorKind::MalformedMessage, "sync message without the sync magic"};
        handler_.on_sync(SyncMessage{offset});
        return std::nullopt;
      }
      case type::kDropout: {
        handler_.on_dropout(DropoutMessage{offset, load_le<uint16_t>(payload.data())});
        return std::nullopt;
      }
      case type::kFlagBits:
        return Problem{ErrorKind::UnexpectedMessage,
                       "flag-bits message away from the start of the file"};
      default:
        return Problem{ErrorKind::UnknownMessageType, "unhandled type " + type_text(msg_type)};
    }
  }

  std::span<const uint8_t> file_;
  DataHandler& handler_;
  const std::string& source_;
  Framing::MsgIdSet subscribed_;
  Framing framing_;
  bool header_complete_ = false;
  ParseSummary summary_;
};

}  // namespace

Reader::Reader(DataHandler& handler, std::string source_name)
    : handler_(handler), source_name_(std::move(source_name)) {}

ParseSummary Reader::parse(std::span<const uint8_t> file) {
  Parse parse(file, handler_, source_name_);
  return parse.run();
}

ParseSummary read_file(const std::filesystem::path& path, DataHandler& handler) {
  const std::vector<uint8_t> bytes = read_file_bytes(path);
  return Reader(handler, path.string()).parse(bytes);
}

}  // namespace nrtrack::ulog
