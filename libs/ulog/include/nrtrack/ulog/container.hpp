// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/ulog/container.hpp — a DataHandler that keeps a whole log in memory, and its queries.
//
// This is what `nrtrack replay` uses: load_log(path), then topics(), topic(name)->columns(...),
// info_strings(), dropout_stats(), logged_messages(). Semantics follow pyulog where it defines
// them (parameters in the definitions section are initial, later ones are changes stamped with
// the latest data timestamp; the last timestamp is the largest data timestamp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "nrtrack/ulog/handler.hpp"
#include "nrtrack/ulog/topic.hpp"
#include "nrtrack/ulog/value.hpp"

namespace nrtrack::ulog {

// "EMERGENCY", "ALERT", "CRITICAL", "ERROR", "WARNING", "NOTICE", "INFO", "DEBUG" for the ASCII
// levels '0'..'7' (pyulog's spelling), "UNKNOWN" otherwise.
std::string_view log_level_name(uint8_t level);

struct LoggedMessage {
  uint64_t offset = 0;
  uint8_t level = 0;
  bool tagged = false;
  uint16_t tag = 0;
  uint64_t timestamp_us = 0;
  std::string text;

  std::string_view level_name() const { return log_level_name(level); }
};

struct Dropout {
  uint64_t offset = 0;
  uint64_t timestamp_us = 0;  // latest data timestamp before it
  uint16_t duration_ms = 0;
};

struct DropoutStats {
  size_t count = 0;
  uint64_t total_ms = 0;
  uint16_t max_ms = 0;
  double mean_ms = 0.0;
};

struct ChangedParameter {
  uint64_t timestamp_us = 0;
  std::string name;
  Value value;
};

struct TopicSummary {
  std::string name;
  uint8_t multi_id = 0;
  uint16_t msg_id = 0;
  uint32_t message_size = 0;
  size_t samples = 0;
};

template <class T>
using NameMap = std::map<std::string, T, std::less<>>;

class LogContainer : public DataHandler {
 public:
  // At most this many ParseErrors are kept (error_count() still counts all): a badly damaged
  // file can produce one per message.
  static constexpr size_t kMaxStoredErrors = 1000;

  // Hands the container the buffer about to be parsed: samples inside it are then referenced
  // rather than copied, and the container keeps the buffer alive. Without it (or for payloads
  // outside it) samples are copied into the container's own storage. load_log(path) does this.
  void keep_file(std::shared_ptr<const std::vector<uint8_t>> file) { file_ = std::move(file); }

  // --- DataHandler
  void on_file_header(const FileHeader& header) override;
  void on_flag_bits(const FlagBits& flags) override;
  void on_format(const FormatMessage& message) override;
  void on_info(const InfoMessage& message) override;
  void on_multi_info(const MultiInfoMessage& message) override;
  void on_parameter(const ParameterMessage& message) override;
  void on_parameter_default(const ParameterDefaultMessage& message) override;
  void on_header_complete() override;
  void on_add_subscription(const AddSubscriptionMessage& message) override;
  void on_remove_subscription(const RemoveSubscriptionMessage& message) override;
  void on_data(const DataMessage& message) override;
  void on_logged_string(const LoggedStringMessage& message) override;
  void on_dropout(const DropoutMessage& message) override;
  void on_sync(const SyncMessage& message) override;
  void on_error(const ParseError& error) override;

  // --- header
  const FileHeader& file_header() const { return header_; }
  const FlagBits& flag_bits() const { return flags_; }  // all zero if the file had none
  bool header_complete() const { return header_complete_; }
  uint64_t start_timestamp() const { return header_.timestamp_us; }
  uint64_t last_timestamp() const { return last_timestamp_; }
  const FormatMap& formats() const { return formats_; }

  // --- topics
  // Sorted by (name, multi_id); subscriptions without samples only if include_empty.
  std::vector<TopicSummary> topics(bool include_empty = false) const;
  const Topic* topic(std::string_view name, uint8_t multi_id = 0) const;  // nullptr if absent
  const Topic* topic_by_msg_id(uint16_t msg_id) const;
  // Every subscription in the order the file added them.
  const std::vector<std::unique_ptr<Topic>>& subscriptions() const { return topics_; }

  // --- info and parameters
  const NameMap<Value>& info() const { return info_; }
  NameMap<std::string> info_strings() const;  // Value::to_string() of each
  const NameMap<std::vector<std::vector<Value>>>& multi_info() const { return multi_info_; }
  const NameMap<Value>& initial_parameters() const { return initial_parameters_; }
  const std::vector<ChangedParameter>& changed_parameters() const { return changed_parameters_; }
  // bit 0: system-wide defaults, bit 1: current-configuration defaults.
  const NameMap<Value>& default_parameters(unsigned bit) const;

  // --- events
  const std::vector<LoggedMessage>& logged_messages() const { return logged_; }
  const std::vector<Dropout>& dropouts() const { return dropouts_; }
  DropoutStats dropout_stats() const;
  size_t sync_count() const { return sync_count_; }

  // --- problems
  const std::vector<ParseError>& errors() const { return errors_; }
  size_t error_count() const { return error_count_; }
  // Data samples that were not stored: no usable subscription, or a size that does not fit.
  size_t dropped_samples() const { return dropped_samples_; }

 private:
  void record(uint64_t offset, ErrorKind kind, std::string detail);
  // Where a sample's bytes will stay valid: inside file_, or a copy in the arena.
  const uint8_t* stable_sample(std::span<const uint8_t> payload);

  FileHeader header_;
  FlagBits flags_;
  bool header_complete_ = false;
  uint64_t last_timestamp_ = 0;
  FormatMap formats_;
  std::vector<std::unique_ptr<Topic>> topics_;
  // Per msg_id: index into topics_, kNoTopic, or kUnusable (its format did not resolve).
  static constexpr int32_t kNoTopic = -1;
  static constexpr int32_t kUnusable = -2;
  std::vector<int32_t> topic_by_msg_id_;
  NameMap<Value> info_;
  NameMap<std::vector<std::vector<Value>>> multi_info_;
  NameMap<Value> initial_parameters_;
  std::vector<ChangedParameter> changed_parameters_;
  std::map<unsigned, NameMap<Value>> default_parameters_;
  std::vector<LoggedMessage> logged_;
  std::vector<Dropout> dropouts_;
  size_t sync_count_ = 0;
  std::vector<ParseError> errors_;
  size_t error_count_ = 0;
  size_t dropped_samples_ = 0;
  std::shared_ptr<const std::vector<uint8_t>> file_;
  // Copies of samples that are not in file_: fixed-size chunks that never move.
  std::vector<std::unique_ptr<uint8_t[]>> arena_;
  size_t arena_free_ = 0;  // bytes left at the end of arena_.back()
};

// Reads and parses a whole file into a container; throws UlogError on a fatal error.
LogContainer load_log(const std::filesystem::path& path);
// The same for a file image already in memory.
LogContainer load_log(std::span<const uint8_t> file, std::string source_name = "<memory>");

}  // namespace nrtrack::ulog
