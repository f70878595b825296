// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/ulog/topic.hpp — one subscription (topic name + multi id) and all its samples.
//
// A topic keeps a pointer per sample, not a copy: the samples stay where they are in the file
// buffer the LogContainer holds (copying them doubled the memory a parse touches, and fresh
// pages were most of the load time). Each sample is message_size() bytes: the logger may drop a
// struct's trailing padding, so that is all that is read. Fields are read by flattened path, as
// pyulog names them: "timestamp", "x", "q[0]", "accel.x".
#pragma once

#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "nrtrack/ulog/format.hpp"

namespace nrtrack::ulog {

class Topic {
 public:
  Topic(std::string name, uint8_t multi_id, uint16_t msg_id, MessageFormat format, Layout layout);

  const std::string& name() const { return name_; }
  uint8_t multi_id() const { return multi_id_; }
  uint16_t msg_id() const { return msg_id_; }
  const MessageFormat& format() const { return format_; }
  const std::vector<FlatField>& fields() const { return layout_.fields; }
  uint32_t message_size() const { return layout_.size; }    // bytes kept per sample
  uint32_t full_size() const { return layout_.full_size; }  // with trailing padding

  size_t size() const { return samples_.size(); }  // number of samples
  bool empty() const { return samples_.empty(); }

  // The stored bytes of sample `index`; std::out_of_range past the end.
  std::span<const uint8_t> raw(size_t index) const;

  // Field lookup by flattened path: nullptr / std::out_of_range when the topic has no such field.
  const FlatField* find_field(std::string_view path) const;
  const FlatField& field(std::string_view path) const;

  // One value as double. Look the field up once and use the FlatField overload in loops.
  double value(size_t index, const FlatField& field) const;
  double value(size_t index, std::string_view path) const;

  // All samples of one field, or of several ("timestamp" gives microseconds).
  std::vector<double> column(std::string_view path) const;
  std::vector<std::vector<double>> columns(std::span<const std::string_view> paths) const;
  std::vector<std::vector<double>> columns(std::initializer_list<std::string_view> paths) const;

  // The "timestamp" field exactly (microseconds); empty when the format has none.
  std::vector<uint64_t> timestamps() const;
  const FlatField* timestamp_field() const {
    return timestamp_index_ < 0 ? nullptr : &layout_.fields[static_cast<size_t>(timestamp_index_)];
  }

  // Whether a data payload of `size` bytes fits the format: message_size() <= size <=
  // full_size(), as the logger may or may not write trailing padding.
  bool fits(size_t size) const { return size >= layout_.size && size <= layout_.full_size; }
  // Adds a sample that fits(). Only its pointer is kept: the bytes must outlive the Topic
  // (LogContainer keeps the file buffer or a copy for as long as it lives).
  void add_sample(const uint8_t* sample) { samples_.push_back(sample); }

 private:
  std::string name_;
  uint8_t multi_id_;
  uint16_t msg_id_;
  MessageFormat format_;
  Layout layout_;
  int32_t timestamp_index_ = -1;  // into layout_.fields; -1: no integer "timestamp" field
  std::vector<const uint8_t*> samples_;
};

}  // namespace nrtrack::ulog
