// The stats table writes each named field of a struct into the plan's stats: counts as doubles,
// unset optionals not at all, each name followed by the suffix.

#include "stats_table.h"

#include <catch2/catch.hpp>

#include <optional>

namespace dualarm::detail {
namespace {

struct Counts {
  long a = 0;
  std::optional<double> b;
};

constexpr StatRow<Counts, long> kLongs[] = {{"a", &Counts::a}};
constexpr StatRow<Counts, std::optional<double>> kOptionals[] = {{"b", &Counts::b}};

TEST_CASE("the stats table writes counts and set optionals under their names", "[stats]") {
  Counts c;
  c.a = 7;
  Plan plan;
  write_stats(plan, c, kLongs);
  write_stats(plan, c, kOptionals);
  CHECK(plan.stats.at("a") == 7.0);
  CHECK(plan.stats.count("b") == 0);
  c.b = 2.5;
  write_stats(plan, c, kOptionals, "_p01");
  CHECK(plan.stats.at("b_p01") == 2.5);
  CHECK(plan.stats.size() == 2);
}

}  // namespace
}  // namespace dualarm::detail
