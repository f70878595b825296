// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/ulog/reader.hpp — walks a ULog file image and calls a DataHandler for each message.
//
// The whole file is parsed from one in-memory buffer (read it once with read_file_bytes); the
// handler sees views into that buffer. Recovery follows the ULog specification: a damaged
// message is reported through on_error() and reading resumes at the next sync marker or at the
// next run of valid message headers (docs/ulog.md), never reading outside the buffer.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "nrtrack/ulog/handler.hpp"

namespace nrtrack::ulog {

struct ParseSummary {
  uint64_t file_bytes = 0;
  uint64_t messages = 0;       // messages handed to the handler
  uint64_t errors = 0;         // recoverable errors reported through on_error()
  uint64_t bytes_skipped = 0;  // bytes passed over while resynchronising
  uint64_t appended_sections = 0;
};

class Reader {
 public:
  // `source_name` (usually the path) prefixes the text of every UlogError.
  explicit Reader(DataHandler& handler, std::string source_name = "<memory>");

  // Parses a complete file image. Throws UlogError on a fatal error (after on_error()).
  ParseSummary parse(std::span<const uint8_t> file);

 private:
  DataHandler& handler_;
  std::string source_name_;
};

// The bytes of a file, read in one go; throws UlogError (CannotOpen) naming the path.
std::vector<uint8_t> read_file_bytes(const std::filesystem::path& path);

// read_file_bytes + Reader::parse, with the path as the source name.
ParseSummary read_file(const std::filesystem::path& path, DataHandler& handler);

}  // namespace nrtrack::ulog
