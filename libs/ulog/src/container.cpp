// SPDX-License-Identifier: BSD-3-Clause
// container.cpp — LogContainer: keeps every message of a log and answers queries on it.
#include "nrtrack/ulog/container.hpp"

#include <algorithm>
#include <cstring>

#include "nrtrack/ulog/reader.hpp"

namespace nrtrack::ulog {

std::string_view log_level_name(uint8_t level) {
  static constexpr std::string_view kNames[] = {"EMERGENCY", "ALERT",  "CRITICAL", "ERROR",
                                                "WARNING",   "NOTICE", "INFO",     "DEBUG"};
  if (level >= '0' && level <= '7') return kNames[level - '0'];
  return "UNKNOWN";
}

void LogContainer::record(uint64_t offset, ErrorKind kind, std::string detail) {
  ++error_count_;
  if (errors_.size() < kMaxStoredErrors)
    errors_.push_back(ParseError{offset, offset, kind, std::move(detail)});
}

void LogContainer::on_error(const ParseError& error) {
  ++error_count_;
  if (errors_.size() < kMaxStoredErrors) errors_.push_back(error);
}

void LogContainer::on_file_header(const FileHeader& header) {
  header_ = header;
  last_timestamp_ = header.timestamp_us;  // pyulog: the duration counts from the header
}

void LogContainer::on_flag_bits(const FlagBits& flags) { flags_ = flags; }

void LogContainer::on_format(const FormatMessage& message) {
  const auto [it, inserted] = formats_.try_emplace(message.format.name, message.format);
  if (!inserted) {
    it->second = message.format;  // the later definition wins, as in pyulog
    record(message.offset, ErrorKind::DuplicateFormat,
           "format '" + message.format.name + "' defined again; the later one is used");
  }
}

void LogContainer::on_info(const InfoMessage& message) {
  info_.insert_or_assign(std::string(message.entry.key),
                         Value(message.entry.type_name, message.entry.value));
}

void LogContainer::on_multi_info(const MultiInfoMessage& message) {
  // pyulog: a continued entry extends the key's last list; otherwise it starts a new list.
  auto& lists = multi_info_[std::string(message.entry.key)];
  Value value(message.entry.type_name, message.entry.value);
  if (message.is_continued && !lists.empty())
    lists.back().push_back(std::move(value));
  else
    lists.push_back({std::move(value)});
}

void LogContainer::on_parameter(const ParameterMessage& message) {
  Value value(message.entry.type_name, message.entry.value);
  if (!header_complete_)
    initial_parameters_.insert_or_assign(std::string(message.entry.key), std::move(value));
  else
    changed_parameters_.push_back(
        ChangedParameter{last_timestamp_, std::string(message.entry.key), std::move(value)});
}

void LogContainer::on_parameter_default(const ParameterDefaultMessage& message) {
  for (unsigned bit = 0; bit < 8; ++bit)
    if (message.default_types & (1u << bit))
      default_parameters_[bit].insert_or_assign(
          std::string(message.entry.key), Value(message.entry.type_name, message.entry.value));
}

void LogContainer::on_header_complete() { header_complete_ = true; }

void LogContainer::on_add_subscription(const AddSubscriptionMessage& message) {
  const std::string name(message.message_name);
  if (topic_by_msg_id_.size() <= message.msg_id)
    topic_by_msg_id_.resize(message.msg_id + 1u, kNoTopic);
  int32_t& slot = topic_by_msg_id_[message.msg_id];
  if (slot >= 0) {
    const Topic& existing = *topics_[static_cast<size_t>(slot)];
    if (existing.name() == name && existing.multi_id() == message.multi_id) return;  // repeated
    record(message.offset, ErrorKind::DuplicateSubscription,
           "msg_id " + std::to_string(message.msg_id) + " moved from '" + existing.name() +
               "' to '" + name + "'");
  }
  std::string why;
  auto layout = flatten_format(name, formats_, &why);
  if (!layout) {
    record(message.offset, ErrorKind::UnresolvedFormat,
           "subscription '" + name + "' (msg_id " + std::to_string(message.msg_id) + "): " + why);
    slot = kUnusable;  // its data is dropped without an error per sample
    return;
  }
  topics_.push_back(std::make_unique<Topic>(name, message.multi_id, message.msg_id,
                                            formats_.find(name)->second, std::move(*layout)));
  slot = static_cast<int32_t>(topics_.size() - 1);
}

void LogContainer::on_remove_subscription(const RemoveSubscriptionMessage& message) {
  if (message.msg_id < topic_by_msg_id_.size()) topic_by_msg_id_[message.msg_id] = kNoTopic;
}

void LogContainer::on_data(const DataMessage& message) {
  const int32_t slot =
      message.msg_id < topic_by_msg_id_.size() ? topic_by_msg_id_[message.msg_id] : kNoTopic;
  if (slot < 0) {
    ++dropped_samples_;
    if (slot == kNoTopic)
      record(message.offset, ErrorKind::UnknownSubscription,
             "data for msg_id " + std::to_string(message.msg_id) + " without a subscription");
    return;
  }
  Topic& topic = *topics_[static_cast<size_t>(slot)];
  if (!topic.fits(message.payload.size())) {
    ++dropped_samples_;
    record(message.offset, ErrorKind::DataSizeMismatch,
           "data for '" + topic.name() + "' has " + std::to_string(message.payload.size()) +
               " bytes, its format " + std::to_string(topic.message_size()) + " to " +
               std::to_string(topic.full_size()));
    return;
  }
  topic.add_sample(stable_sample(message.payload.first(topic.message_size())));
  if (const FlatField* t = topic.timestamp_field()) {
    const uint64_t timestamp = decode_uint64(t->type, message.payload.data() + t->offset);
    last_timestamp_ = std::max(last_timestamp_, timestamp);
  }
}

const uint8_t* LogContainer::stable_sample(std::span<const uint8_t> payload) {
  if (file_) {
    // Compared as integers: relational operators on pointers into different arrays are
    // unspecified.
    const auto p = reinterpret_cast<uintptr_t>(payload.data());
    const auto begin = reinterpret_cast<uintptr_t>(file_->data());
    if (p >= begin && p - begin <= file_->size() && payload.size() <= file_->size() - (p - begin))
      return payload.data();
  }
  // 64 KiB holds the largest payload a message can carry (65533 bytes) and stays below glibc's
  // mmap threshold, so chunks come from (and go back to) the heap rather than fresh pages.
  constexpr size_t kChunk = size_t{64} << 10;
  if (arena_.empty() || payload.size() > arena_free_) {
    arena_.push_back(std::make_unique_for_overwrite<uint8_t[]>(kChunk));
    arena_free_ = kChunk;
  }
  uint8_t* copy = arena_.back().get() + (kChunk - arena_free_);
  if (!payload.empty()) std::memcpy(copy, payload.data(), payload.size());
  arena_free_ -= payload.size();
  return copy;
}

void LogContainer::on_logged_string(const LoggedStringMessage& message) {
  logged_.push_back(LoggedMessage{message.offset, message.level, message.tagged, message.tag,
                                  message.timestamp_us, std::string(message.text)});
}

void LogContainer::on_dropout(const DropoutMessage& message) {
  dropouts_.push_back(Dropout{message.offset, last_timestamp_, message.duration_ms});
}

void LogContainer::on_sync(const SyncMessage&) { ++sync_count_; }

std::vector<TopicSummary> LogContainer::topics(bool include_empty) const {
  std::vector<TopicSummary> out;
  for (const auto& t : topics_)
    if (include_empty || !t->empty())
      out.push_back(
          TopicSummary{t->name(), t->multi_id(), t->msg_id(), t->message_size(), t->size()});
  std::stable_sort(out.begin(), out.end(), [](const TopicSummary& a, const TopicSummary& b) {
    return a.name != b.name ? a.name < b.name : a.multi_id < b.multi_id;
  });
  return out;
}

const Topic* LogContainer::topic(std::string_view name, uint8_t multi_id) const {
  for (const auto& t : topics_)
    if (t->name() == name && t->multi_id() == multi_id) return t.get();
  return nullptr;
}

const Topic* LogContainer::topic_by_msg_id(uint16_t msg_id) const {
  if (msg_id >= topic_by_msg_id_.size() || topic_by_msg_id_[msg_id] < 0) return nullptr;
  return topics_[static_cast<size_t>(topic_by_msg_id_[msg_id])].get();
}

NameMap<std::string> LogContainer::info_strings() const {
  NameMap<std::string> out;
  for (const auto& [key, value] : info_) out.emplace(key, value.to_string());
  return out;
}

const NameMap<Value>& LogContainer::default_parameters(unsigned bit) const {
  static const NameMap<Value> kEmpty;
  const auto it = default_parameters_.find(bit);
  return it == default_parameters_.end() ? kEmpty : it->second;
}

DropoutStats LogContainer::dropout_stats() const {
  DropoutStats stats;
  stats.count = dropouts_.size();
  for (const Dropout& d : dropouts_) {
    stats.total_ms += d.duration_ms;
    stats.max_ms = std::max(stats.max_ms, d.duration_ms);
  }
  if (stats.count)
    stats.mean_ms = static_cast<double>(stats.total_ms) / static_cast<double>(stats.count);
  return stats;
}

LogContainer load_log(std::span<const uint8_t> file, std::string source_name) {
  LogContainer log;  // samples are copied: the caller owns `file`
  Reader(log, std::move(source_name)).parse(file);
  return log;
}

LogContainer load_log(const std::filesystem::path& path) {
  auto file = std::make_shared<const std::vector<uint8_t>>(read_file_bytes(path));
  LogContainer log;
  log.keep_file(file);
  Reader(log, path.string()).parse(*file);
  return log;
}

}  // namespace nrtrack::ulog
