// SPDX-License-Identifier: BSD-3-Clause
// cli_replay_topics.cpp — `nrtrack replay LOG --topics`: what a PX4 ULog holds.
#include <nrtrack/run/json_writer.hpp>
#include "replay.hpp"

#include <nrtrack/flightlog/readers.hpp>
#include <nrtrack/runlog/run_log.hpp>

#ifdef NRTRACK_HAVE_ULOG
#include <nrtrack/ulog/container.hpp>
#include <nrtrack/ulog/error.hpp>
#endif

#include <cstdio>
#include <iostream>

namespace nrtrack::cli::replay {

void list_topics(const Options& o) {
  const std::string format = o.format.empty() ? flightlog::detect_format(o.log) : o.format;
  if (format != "ulog")
    throw Failure(o.log + ": --topics lists the topics of a PX4 ULog; this is a " + format + " log");
#ifndef NRTRACK_HAVE_ULOG
  throw Failure("this build has no ULog reader");
#else
  ulog::LogContainer log;
  try {
    log = ulog::load_log(o.log);
  } catch (const ulog::UlogError& e) {
    throw Failure(e.what());
  }
  if (log.error_count() > 0 && !o.allow_damaged) {
    const auto& e = log.errors().front();
    throw Failure(o.log + ": byte " + std::to_string(e.offset) + ": " + std::string(ulog::to_string(e.kind)) +
                  ": " + e.detail + " (" + std::to_string(log.error_count()) +
                  " problem(s) in all; --allow-damaged lists what is readable)");
  }
  const auto topics = log.topics();
  const auto info = log.info_strings();
  const auto drops = log.dropout_stats();
  if (o.json) {
    JsonWriter j;
    j.begin_object().key("topics").begin_array();
    for (const auto& t : topics)
      j.begin_object().field("name", t.name).field("multi_id", static_cast<int>(t.multi_id)).field("count", t.samples)
          .end_object();
    j.end_array().key("info").begin_object();
    for (const auto& [k, v] : info) j.field(k, v);
    j.end_object().key("dropouts").begin_object()
        .field("count", drops.count)
        .field("total_ms", static_cast<unsigned long long>(drops.total_ms))
        .field("max_ms", static_cast<int>(drops.max_ms))
        .field("mean_ms", drops.mean_ms)
        .end_object();
    j.key("errors").begin_array();
    for (const auto& e : log.errors())
      j.begin_object().field("offset", static_cast<unsigned long long>(e.offset))
          .field("kind", std::string(ulog::to_string(e.kind))).field("detail", e.detail).end_object();
    j.end_array().end_object();
    std::cout << j.str() << "\n";
    return;
  }
  std::printf("%s: %zu topics, %.1f s logged\n", o.log.c_str(), topics.size(),
              static_cast<double>(log.last_timestamp() - std::min(log.start_timestamp(), log.last_timestamp())) * 1e-6);
  std::printf("  %-40s %8s %10s\n", "topic", "multi_id", "samples");
  for (const auto& t : topics) std::printf("  %-40s %8d %10zu\n", t.name.c_str(), t.multi_id, t.samples);
  std::printf("\n  info\n");
  for (const auto& [k, v] : info) {
    if (k.rfind("perf_", 0) == 0) continue;  // perf counters and task tables: see --json
    std::printf("    %-24s %s\n", k.c_str(), v.size() > 80 ? (v.substr(0, 77) + "...").c_str() : v.c_str());
  }
  if (drops.count)
    std::printf("\n  dropouts: %zu, %llu ms in all, longest %u ms\n", drops.count,
                static_cast<unsigned long long>(drops.total_ms), static_cast<unsigned>(drops.max_ms));
  else
    std::printf("\n  no dropouts\n");
  for (const auto& e : log.errors())
    std::printf("  damage at byte %llu: %s: %s\n", static_cast<unsigned long long>(e.offset),
                std::string(ulog::to_string(e.kind)).c_str(), e.detail.c_str());
#endif
}

}  // namespace nrtrack::cli::replay
