#include "bench_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <utility>

namespace dualarm::cli {
namespace {

bool is_timing_stat(const std::string& key) {
  return key.size() >= 3 && key.compare(key.size() - 3, 3, "_ms") == 0;
}

// "time_ms" first, then the phases in the stats' (alphabetical) order.
std::vector<std::string> timing_keys(const std::vector<BenchRun>& runs) {
  std::set<std::string> phases;
  bool total = false;
  for (const BenchRun& run : runs) {
    for (const auto& [key, value] : run.stats) {
      if (key == "time_ms") {
        total = true;
      } else if (is_timing_stat(key)) {
        phases.insert(key);
      }
    }
  }
  std::vector<std::string> keys;
  if (total) keys.push_back("time_ms");
  keys.insert(keys.end(), phases.begin(), phases.end());
  return keys;
}

std::string status_of(const std::vector<BenchRun>& runs) {
  for (const BenchRun& run : runs) {
    if (run.status != runs.front().status) return "mixed";
  }
  return to_string(runs.front().status);
}

std::string regrasps_of(const std::vector<BenchRun>& runs) {
  const auto it = runs.front().stats.find("regrasps");
  if (it == runs.front().stats.end()) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.0f", it->second);
  return text;
}

std::string padded(const std::string& text, std::size_t width, bool right = false) {
  if (text.size() >= width) return text;
  const std::string fill(width - text.size(), ' ');
  return right ? fill + text : text + fill;
}

std::string milliseconds(double ms) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", ms);
  return text;
}

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

}  // namespace

Spread spread_of(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  Spread s;
  s.min = values.front();
  s.max = values.back();
  s.median = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  return s;
}

double percentile_of(std::vector<double> values, double percent) {
  std::sort(values.begin(), values.end());
  const double n = static_cast<double>(values.size());
  // the rank ceil(p n), from 1; the small slack keeps 95 % of 20 at rank 19 despite rounding
  const double rank = std::ceil(percent / 100.0 * n - 1e-9);
  const std::size_t index = static_cast<std::size_t>(std::clamp(rank, 1.0, n)) - 1;
  return values[index];
}

std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  // x86 writes "model name"; some ARM kernels only "Hardware" or "Processor"
  for (const char* field : {"model name", "Hardware", "Processor"}) {
    cpuinfo.clear();
    cpuinfo.seekg(0);
    while (std::getline(cpuinfo, line)) {
      const auto colon = line.find(':');
      if (colon == std::string::npos || trimmed(line.substr(0, colon)) != field) continue;
      const std::string value = trimmed(line.substr(colon + 1));
      if (!value.empty()) return value;
    }
  }
  return "unknown CPU";
}

std::string machine_line(const std::string& cpu, unsigned cores, const std::string& build_info) {
  const nlohmann::json info = nlohmann::json::parse(build_info);
  std::string line = "machine: ";
  line += cpu;
  line += ", ";
  line += std::to_string(cores);
  line += cores == 1 ? " core" : " cores";
  line += "; build: ";
  line += info.value("build_type", "?");
  line += ", ";
  line += info.value("compiler", "?");
  line += ", ";
  line += info.value("target", "?");
  return line;
}

std::string bench_table(const std::vector<SceneBench>& scenes) {
  std::size_t scene_width = 5;
  std::size_t status_width = 6;
  std::size_t stat_width = 4;
  for (const SceneBench& s : scenes) {
    scene_width = std::max(scene_width, s.scene.size());
    if (s.skipped || s.runs.empty()) continue;
    status_width = std::max(status_width, status_of(s.runs).size());
    for (const std::string& key : timing_keys(s.runs))
      stat_width = std::max(stat_width, key.size());
  }
  constexpr std::size_t kNumberWidth = 10;
  constexpr std::size_t kRegraspsWidth = 8;

  std::string out = padded("scene", scene_width) + "  " + padded("status", status_width) + "  " +
                    padded("regrasps", kRegraspsWidth, true) + "  " + padded("stat", stat_width) +
                    "  " + padded("median", kNumberWidth, true) + "  " +
                    padded("min", kNumberWidth, true) + "  " + padded("max", kNumberWidth, true) +
                    "\n";
  std::string notes;
  for (const SceneBench& s : scenes) {
    if (s.skipped || s.runs.empty()) {
      out += padded(s.scene, scene_width) + "  skipped: " + s.skip_reason + "\n";
      continue;
    }
    const std::string lead = padded(s.scene, scene_width) + "  " +
                             padded(status_of(s.runs), status_width) + "  " +
                             padded(regrasps_of(s.runs), kRegraspsWidth, true) + "  ";
    const std::string blank(lead.size(), ' ');
    const std::vector<std::string> keys = timing_keys(s.runs);
    if (keys.empty()) out += lead + "(no timing stats)\n";
    for (std::size_t k = 0; k < keys.size(); ++k) {
      std::vector<double> values;
      for (const BenchRun& run : s.runs) {
        const auto it = run.stats.find(keys[k]);
        if (it != run.stats.end()) values.push_back(it->second);
      }
      const Spread t = spread_of(values);
      out += (k == 0 ? lead : blank) + padded(keys[k], stat_width) + "  " +
             padded(milliseconds(t.median), kNumberWidth, true) + "  " +
             padded(milliseconds(t.min), kNumberWidth, true) + "  " +
             padded(milliseconds(t.max), kNumberWidth, true) + "\n";
    }
    std::set<std::string> digests;
    for (const BenchRun& run : s.runs) digests.insert(run.digest);
    if (digests.size() > 1) {
      notes += "note: the ";
      notes += std::to_string(s.runs.size());
      notes += " runs of ";
      notes += s.scene;
      notes += " gave ";
      notes += std::to_string(digests.size());
      notes += " different plans\n";
    }
  }
  return out + notes;
}

namespace {

// "85.0%"
std::string rate_text(std::size_t solved, std::size_t runs) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f%%",
                100.0 * static_cast<double>(solved) / static_cast<double>(runs));
  return text;
}

// The items of a count map, most frequent first, then in the key's order.
template <typename Key>
std::vector<std::pair<Key, std::size_t>> by_frequency(const std::map<Key, std::size_t>& counts) {
  std::vector<std::pair<Key, std::size_t>> items(counts.begin(), counts.end());
  std::stable_sort(items.begin(), items.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  return items;
}

}  // namespace

std::string seeds_table(const std::vector<SceneBench>& scenes) {
  std::size_t scene_width = 5;
  for (const SceneBench& s : scenes) scene_width = std::max(scene_width, s.scene.size());
  constexpr std::size_t kCountWidth = 6;
  constexpr std::size_t kNumberWidth = 10;
  constexpr std::size_t kSolvedNumberWidth = 13;
  std::string out = padded("scene", scene_width) + "  " + padded("runs", kCountWidth, true) + "  " +
                    padded("solved", kCountWidth, true) + "  " + padded("rate", kCountWidth, true) +
                    "  " + padded("median", kNumberWidth, true) + "  " +
                    padded("p95", kNumberWidth, true) + "  " +
                    padded("median_solved", kSolvedNumberWidth, true) + "  " +
                    padded("p95_solved", kSolvedNumberWidth, true) + "\n";
  const std::string blank(scene_width, ' ');
  for (const SceneBench& s : scenes) {
    if (s.skipped || s.runs.empty()) {
      out += padded(s.scene, scene_width) + "  skipped: " + s.skip_reason + "\n";
      continue;
    }
    std::vector<double> all;
    std::vector<double> solved;
    std::map<std::string, std::size_t> by_status;
    std::map<std::pair<std::string, std::string>, std::size_t> by_message;
    for (const BenchRun& run : s.runs) {
      const auto it = run.stats.find("time_ms");
      const bool timed = it != run.stats.end();
      if (timed) all.push_back(it->second);
      if (run.status == PlanStatus::Solved) {
        if (timed) solved.push_back(it->second);
        continue;
      }
      ++by_status[to_string(run.status)];
      ++by_message[{to_string(run.status), run.message}];
    }
    const std::size_t solved_count = s.runs.size() - [&] {
      std::size_t n = 0;
      for (const auto& [status, count] : by_status) n += count;
      return n;
    }();
    const auto number = [](const std::vector<double>& values, bool p95, std::size_t width) {
      if (values.empty()) return padded("-", width, true);
      return padded(milliseconds(p95 ? percentile_of(values, 95.0) : spread_of(values).median),
                    width, true);
    };
    out += padded(s.scene, scene_width) + "  " +
           padded(std::to_string(s.runs.size()), kCountWidth, true) + "  " +
           padded(std::to_string(solved_count), kCountWidth, true) + "  " +
           padded(rate_text(solved_count, s.runs.size()), kCountWidth, true) + "  " +
           number(all, false, kNumberWidth) + "  " + number(all, true, kNumberWidth) + "  " +
           number(solved, false, kSolvedNumberWidth) + "  " +
           number(solved, true, kSolvedNumberWidth) + "\n";
    if (by_status.empty()) continue;
    std::string counts;
    for (const auto& [status, count] : by_frequency(by_status)) {
      counts += counts.empty() ? "" : ", ";
      counts += std::to_string(count) + " " + status;
    }
    out += blank + "  not solved: " + counts + "\n";
    for (const auto& [key, count] : by_frequency(by_message)) {
      out += blank + "  " + padded(std::to_string(count), kCountWidth, true) + "  " + key.first +
             (key.second.empty() ? "" : ": " + key.second) + "\n";
    }
  }
  return out;
}

}  // namespace dualarm::cli
