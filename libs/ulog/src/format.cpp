// SPDX-License-Identifier: BSD-3-Clause
// format.cpp — parsing 'F' message text and flattening a format into a sample layout.
#include "nrtrack/ulog/format.hpp"

#include <cstddef>
#include <unordered_map>

namespace nrtrack::ulog {
namespace {

void set_error(std::string* error, std::string text) {
  if (error) *error = std::move(text);
}

// Largest struct a data message can carry: msg_size is 16 bits and includes the msg_id.
constexpr uint64_t kMaxStructSize = 65535 - 2;
// Nesting deeper than this is refused: PX4 nests a few levels, and a chain of formats crafted to
// nest thousands deep must not exhaust the stack.
constexpr int kMaxNestingDepth = 32;
// Bytes of field paths one flattening may produce: a long field name inside a large nested
// array could otherwise multiply into gigabytes of path text.
constexpr size_t kMaxPathBytes = size_t{16} << 20;

// Format name -> struct size, computed depth-first with cycle detection. Sizes are capped just
// above kMaxStructSize, so a hostile format ("a: b[65535] x" nested ten deep) cannot overflow or
// make the flattening below allocate without bound.
class SizeSolver {
 public:
  explicit SizeSolver(const FormatMap& formats) : formats_(formats) {}

  std::optional<uint64_t> size_of(std::string_view name, std::string* error, int depth = 0) {
    if (depth > kMaxNestingDepth) {
      set_error(error, "formats nest more than " + std::to_string(kMaxNestingDepth) + " deep");
      return std::nullopt;
    }
    auto it = formats_.find(name);
    if (it == formats_.end()) {
      set_error(error, "no format named '" + std::string(name) + "'");
      return std::nullopt;
    }
    const std::string& key = it->first;
    auto [state, inserted] = state_.try_emplace(key, State{});
    if (!inserted) {
      if (state->second.done) return state->second.size;
      set_error(error, "format '" + key + "' contains itself");
      return std::nullopt;
    }
    uint64_t total = 0;
    for (const Field& field : it->second.fields) {
      uint64_t element = 0;
      if (field.basic) {
        element = basic_type_size(*field.basic);
      } else {
        auto nested = size_of(field.type_name, error, depth + 1);
        if (!nested) return std::nullopt;
        element = *nested;
      }
      total += element * field.array_size;
      if (total > kMaxStructSize) {
        set_error(error, "format '" + key + "' is larger than a message can carry");
        return std::nullopt;
      }
    }
    // Re-find: recursion may have rehashed the map.
    auto& done = state_[key];
    done.done = true;
    done.size = total;
    return total;
  }

 private:
  struct State {
    bool done = false;
    uint64_t size = 0;
  };
  const FormatMap& formats_;
  std::unordered_map<std::string, State> state_;
};

// False when the path budget runs out.
bool expand(const MessageFormat& format, const FormatMap& formats, const std::string& prefix,
            uint32_t& offset, size_t& path_budget, std::vector<FlatField>& out) {
  for (const Field& field : format.fields) {
    // pyulog names an element "name[i]" only for arrays of more than one element.
    const bool indexed = field.array_size > 1;
    for (uint32_t i = 0; i < field.array_size; ++i) {
      std::string path = prefix + field.name;
      if (indexed) path.append("[").append(std::to_string(i)).append("]");
      if (path.size() > path_budget) return false;
      path_budget -= path.size();
      if (field.basic) {
        out.push_back(FlatField{std::move(path), *field.basic, offset});
        offset += basic_type_size(*field.basic);
      } else {
        // Resolved by SizeSolver beforehand, so the nested format exists and is acyclic.
        if (!expand(formats.find(field.type_name)->second, formats, path + ".", offset, path_budget,
                    out))
          return false;
      }
    }
  }
  return true;
}

}  // namespace

std::optional<MessageFormat> parse_format(std::string_view text, std::string* error) {
  const size_t colon = text.find(':');
  if (colon == std::string_view::npos || colon == 0) {
    set_error(error, "format text has no 'name:'");
    return std::nullopt;
  }
  MessageFormat format;
  format.name = std::string(text.substr(0, colon));
  std::string_view rest = text.substr(colon + 1);
  while (!rest.empty()) {
    const size_t semi = rest.find(';');
    const std::string_view item = rest.substr(0, semi);
    rest = semi == std::string_view::npos ? std::string_view{} : rest.substr(semi + 1);
    if (item.empty()) continue;  // trailing ';'
    const size_t space = item.find(' ');
    if (space == std::string_view::npos || space + 1 >= item.size()) {
      set_error(error, "field '" + std::string(item) + "' is not 'type name'");
      return std::nullopt;
    }
    const auto spec = parse_type_spec(item.substr(0, space));
    if (!spec) {
      set_error(error, "field '" + std::string(item) + "' has a malformed type");
      return std::nullopt;
    }
    Field field;
    field.type_name = std::string(spec->base);
    field.basic = spec->basic;
    field.array_size = spec->count;
    field.is_array = spec->is_array;
    field.name = std::string(item.substr(space + 1));
    format.fields.push_back(std::move(field));
  }
  return format;
}

std::optional<Layout> flatten_format(std::string_view name, const FormatMap& formats,
                                     std::string* error) {
  SizeSolver solver(formats);
  const auto size = solver.size_of(name, error);
  if (!size) return std::nullopt;

  Layout layout;
  layout.full_size = static_cast<uint32_t>(*size);
  uint32_t offset = 0;
  size_t path_budget = kMaxPathBytes;
  if (!expand(formats.find(name)->second, formats, std::string{}, offset, path_budget,
              layout.fields)) {
    set_error(error, "format '" + std::string(name) + "' has too many or too long field names");
    return std::nullopt;
  }
  // The logger may leave out a struct's trailing padding, so it is not part of a sample.
  while (!layout.fields.empty() && layout.fields.back().path.starts_with("_padding"))
    layout.fields.pop_back();
  layout.size = layout.fields.empty()
                    ? 0
                    : layout.fields.back().offset + basic_type_size(layout.fields.back().type);
  return layout;
}

}  // namespace nrtrack::ulog
