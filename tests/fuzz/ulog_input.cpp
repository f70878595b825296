// SPDX-License-Identifier: BSD-3-Clause
// ulog_input.cpp — a PX4 ULog: parsed as `replay --topics` and load_log(path) parse it (samples
// referenced in the file buffer, so a read past a sample's end is a read past the file's), every
// query and every field of every sample read back, then as a FlightLog with the damage allowed
// (`replay --allow-damaged`), which copies the samples instead.
#include "flight_checks.hpp"
#include "inputs.hpp"

#include <nrtrack/flightlog/ulog_flight.hpp>
#include <nrtrack/ulog/ulog.hpp>

#include <memory>
#include <vector>

namespace nrtrack::fuzz {

namespace {

void check_topic(const ulog::Topic& topic) {
  for (const ulog::FlatField& f : topic.fields())
    if (f.offset + ulog::basic_type_size(f.type) > topic.message_size())
      throw InvariantBroken("topic '" + topic.name() + "': field '" + f.path + "' ends past the " +
                            std::to_string(topic.message_size()) + "-byte sample");
  const std::vector<uint64_t> stamps = topic.timestamps();
  if (!stamps.empty() && stamps.size() != topic.size())
    throw InvariantBroken("topic '" + topic.name() + "': " + std::to_string(stamps.size()) +
                          " timestamps for " + std::to_string(topic.size()) + " samples");
  for (size_t i = 0; i < topic.size(); ++i)
    for (const ulog::FlatField& f : topic.fields()) (void)topic.value(i, f);
}

void read_everything(const ulog::LogContainer& log) {
  (void)log.topics(true);
  for (const auto& topic : log.subscriptions()) check_topic(*topic);
  (void)log.info_strings();
  for (const auto& [name, lists] : log.multi_info())
    for (const auto& list : lists)
      for (const ulog::Value& v : list) (void)v.to_string();
  for (const auto& [name, v] : log.initial_parameters()) (void)v.to_string();
  for (const auto& p : log.changed_parameters()) (void)p.value.to_string();
  for (unsigned bit : {0u, 1u})
    for (const auto& [name, v] : log.default_parameters(bit)) (void)v.to_string();
  for (const auto& m : log.logged_messages()) (void)m.level_name();
  (void)log.dropout_stats();
}

}  // namespace

void ulog_input(Bytes input) {
  {
    auto file = std::make_shared<const std::vector<uint8_t>>(input.begin(), input.end());
    ulog::LogContainer log;
    log.keep_file(file);
    try {
      ulog::Reader(log, "fuzz.ulg").parse(*file);
    } catch (const ulog::UlogError&) {
      return;  // fatal damage (magic, header): the same bytes fail the FlightLog read too
    }
    read_everything(log);
  }
  flightlog::ULogReadOptions options;
  options.allow_damaged = true;
  flightlog::FlightLog flight;
  try {
    flight = flightlog::read_ulog_flight("fuzz.ulg", as_text(input), options);
  } catch (const runlog::LogError&) {
    return;
  }
  check_and_analyse(flight);
}

}  // namespace nrtrack::fuzz
