// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/ulog/error.hpp — what can go wrong reading a ULog file, and how it is reported.
//
// Two tiers, as in PX4's own readers: a file that cannot be a ULog at all (bad magic, header cut
// short, incompatible flags) is fatal and throws UlogError; damage further in (corrupt or cut
// messages, unknown types) is a ParseError handed to the handler, and reading goes on.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace nrtrack::ulog {

enum class ErrorKind : uint8_t {
  // fatal
  CannotOpen,                // the file could not be opened or read
  BadMagic,                  // the first 7 bytes are not the ULog magic
  TruncatedHeader,           // file header or flag-bits message cut short
  UnsupportedIncompatFlags,  // an incompatible flag this reader does not know is set
  // recoverable
  UnknownVersion,         // header version > 1: read anyway
  BadAppendedOffset,      // an appended-data offset points outside the file or backwards
  TruncatedMessage,       // a message runs past the end of the file or of its section
  CorruptHeader,          // message header with type 0, size 0 or an absurd size
  UnknownMessageType,     // plausible header of a type this reader does not know: skipped
  MalformedMessage,       // known type, but its payload does not parse
  UnexpectedMessage,      // a valid message in a section where the format does not allow it
  UnknownSubscription,    // data (or a removal) for a msg_id with no subscription
  DataSizeMismatch,       // data payload size does not fit its format
  UnresolvedFormat,       // a subscription's format (or a nested type) is missing or cyclic
  DuplicateFormat,        // a second format with the same name replaced the first
  DuplicateSubscription,  // a msg_id subscribed again to another topic
};

std::string_view to_string(ErrorKind kind);
bool is_fatal(ErrorKind kind);

// One problem found while reading. `offset` is the byte offset (from the start of the file) of
// the message or header where it was found; `resume_offset` is where reading went on (the file
// size when it stopped there).
struct ParseError {
  uint64_t offset = 0;
  uint64_t resume_offset = 0;
  ErrorKind kind = ErrorKind::MalformedMessage;
  std::string detail;

  bool fatal() const { return is_fatal(kind); }
};

// Thrown for fatal errors; what() reads "<source>: byte <offset>: <detail>".
class UlogError : public std::runtime_error {
 public:
  UlogError(std::string source, uint64_t offset, ErrorKind kind, std::string_view detail);

  const std::string& source() const { return source_; }
  uint64_t offset() const { return offset_; }
  ErrorKind kind() const { return kind_; }

 private:
  std::string source_;
  uint64_t offset_;
  ErrorKind kind_;
};

}  // namespace nrtrack::ulog
