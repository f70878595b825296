// SPDX-License-Identifier: BSD-3-Clause
// topic.cpp — sample storage of one subscription and field access by path.
#include "nrtrack/ulog/topic.hpp"

#include <stdexcept>

#include "little_endian.hpp"

namespace nrtrack::ulog {

Topic::Topic(std::string name, uint8_t multi_id, uint16_t msg_id, MessageFormat format,
             Layout layout)
    : name_(std::move(name)),
      multi_id_(multi_id),
      msg_id_(msg_id),
      format_(std::move(format)),
      layout_(std::move(layout)) {
  if (const FlatField* t = find_field("timestamp"); t && is_integer(t->type))
    timestamp_index_ = static_cast<int32_t>(t - layout_.fields.data());
}

std::span<const uint8_t> Topic::raw(size_t index) const {
  if (index >= samples_.size())
    throw std::out_of_range("topic '" + name_ + "' has " + std::to_string(samples_.size()) +
                            " samples, no sample " + std::to_string(index));
  return {samples_[index], layout_.size};
}

const FlatField* Topic::find_field(std::string_view path) const {
  for (const FlatField& f : layout_.fields)
    if (f.path == path) return &f;
  return nullptr;
}

const FlatField& Topic::field(std::string_view path) const {
  if (const FlatField* f = find_field(path)) return *f;
  throw std::out_of_range("topic '" + name_ + "' has no field '" + std::string(path) + "'");
}

double Topic::value(size_t index, const FlatField& f) const {
  return decode_double(f.type, raw(index).data() + f.offset);
}

double Topic::value(size_t index, std::string_view path) const { return value(index, field(path)); }

std::vector<double> Topic::column(std::string_view path) const {
  const FlatField& f = field(path);
  std::vector<double> out(samples_.size());
  for (size_t i = 0; i < samples_.size(); ++i)
    out[i] = decode_double(f.type, samples_[i] + f.offset);
  return out;
}

std::vector<std::vector<double>> Topic::columns(std::span<const std::string_view> paths) const {
  std::vector<std::vector<double>> out;
  out.reserve(paths.size());
  for (std::string_view path : paths) out.push_back(column(path));
  return out;
}

std::vector<std::vector<double>> Topic::columns(
    std::initializer_list<std::string_view> paths) const {
  return columns(std::span<const std::string_view>(paths.begin(), paths.size()));
}

std::vector<uint64_t> Topic::timestamps() const {
  std::vector<uint64_t> out;
  const FlatField* t = timestamp_field();
  if (!t) return out;
  out.resize(samples_.size());
  for (size_t i = 0; i < samples_.size(); ++i)
    out[i] = decode_uint64(t->type, samples_[i] + t->offset);
  return out;
}

}  // namespace nrtrack::ulog
