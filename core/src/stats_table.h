#pragma once
// A planner's stats as a table of names and fields, written into the plan's stats by one
// function. Internal to the core.

#include "dualarm/plan.h"

#include <cstddef>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

namespace dualarm::detail {

// A stats struct declares its fields by a list, X(type, name): DUALARM_STAT_FIELD expands it into
// the fields, and a row macro of the struct's .cpp, {#name, &S::name}, into its table.
#define DUALARM_STAT_FIELD(type, name) type name{};

// One row: the stat's name and the field of S that holds it.
template <class S, class T>
using StatRow = std::pair<const char*, T S::*>;

// Each field of `s` in `table` into plan.stats under its name followed by `suffix`; a count is
// written as a double, an unset optional not at all.
template <class S, class T, std::size_t N>
void write_stats(Plan& plan, const S& s, const StatRow<S, T> (&table)[N], const char* suffix = "") {
  for (const auto& [name, field] : table) {
    const T& value = s.*field;
    std::string key = std::string(name) + suffix;
    if constexpr (std::is_same_v<T, std::optional<double>>) {
      if (value) plan.stats[std::move(key)] = *value;
    } else {
      plan.stats[std::move(key)] = static_cast<double>(value);
    }
  }
}

}  // namespace dualarm::detail
