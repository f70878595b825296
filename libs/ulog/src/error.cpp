// SPDX-License-Identifier: BSD-3-Clause
// error.cpp — names of error kinds and the text of UlogError.
#include "nrtrack/ulog/error.hpp"

namespace nrtrack::ulog {

std::string_view to_string(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::CannotOpen:
      return "cannot open";
    case ErrorKind::BadMagic:
      return "bad magic";
    case ErrorKind::TruncatedHeader:
      return "truncated header";
    case ErrorKind::UnsupportedIncompatFlags:
      return "unsupported incompatible flags";
    case ErrorKind::UnknownVersion:
      return "unknown version";
    case ErrorKind::BadAppendedOffset:
      return "bad appended offset";
    case ErrorKind::TruncatedMessage:
      return "truncated message";
    case ErrorKind::CorruptHeader:
      return "corrupt message header";
    case ErrorKind::UnknownMessageType:
      return "unknown message type";
    case ErrorKind::MalformedMessage:
      return "malformed message";
    case ErrorKind::UnexpectedMessage:
      return "unexpected message";
    case ErrorKind::UnknownSubscription:
      return "unknown subscription";
    case ErrorKind::DataSizeMismatch:
      return "data size mismatch";
    case ErrorKind::UnresolvedFormat:
      return "unresolved format";
    case ErrorKind::DuplicateFormat:
      return "duplicate format";
    case ErrorKind::DuplicateSubscription:
      return "duplicate subscription";
  }
  return "unknown error";
}

bool is_fatal(ErrorKind kind) {
  return kind == ErrorKind::CannotOpen || kind == ErrorKind::BadMagic ||
         kind == ErrorKind::TruncatedHeader || kind == ErrorKind::UnsupportedIncompatFlags;
}

namespace {

// Built with append(): GCC 12 warns falsely (-Wrestrict) on chains of std::string operator+.
std::string error_text(const std::string& source, uint64_t offset, std::string_view detail) {
  std::string text;
  text.append(source).append(": byte ").append(std::to_string(offset)).append(": ").append(detail);
  return text;
}

}  // namespace

UlogError::UlogError(std::string source, uint64_t offset, ErrorKind kind, std::string_view detail)
    : std::runtime_error(error_text(source, offset, detail)),
      source_(std::move(source)),
      offset_(offset),
      kind_(kind) {}

}  // namespace nrtrack::ulog
