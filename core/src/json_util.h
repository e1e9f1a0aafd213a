#pragma once
// Checked readers shared by the scene and plan readers. Every problem is recorded with its JSON
// path and the walk goes on, so that one pass reports all the problems of a document.

#include "dualarm/geometry.h"
#include "dualarm/scene.h"
#include "dualarm/scene_io.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace dualarm::json_util {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

// A hostile document could break millions of rules; past this many per list the rest are counted.
constexpr std::size_t kMaxIssues = 100;

// Errors and warnings of one document.
// A string length without bound.
inline constexpr std::size_t kUnlimited = std::numeric_limits<std::size_t>::max();

struct Issues {
  std::vector<InputIssue> errors;
  std::vector<InputIssue> warnings;
  std::size_t dropped_errors = 0;
  std::size_t dropped_warnings = 0;
};

void add_error(Issues& issues, std::string path, std::string message);
void add_warning(Issues& issues, std::string path, std::string message);
bool has_errors(const Issues& issues);
// Appends one summary issue per list for the issues past kMaxIssues.
void close_issues(Issues& issues);

// Paths: `arms[1].links[2]`; keys that are not plain words are quoted: `obstacles[0]["a b"]`.
std::string key_path(std::string_view parent, std::string_view key);
std::string index_path(std::string_view parent, std::size_t index);

// Shortest text that reads back to the same double, with ".0" on whole numbers like JSON writers.
std::string format_number(double x);
// A short rendering of a value for "(got ...)": long strings and containers are cut.
std::string format_value(const Json& value);
// JSON type names for messages: "object", "array", "string", "number", "boolean", "null".
const char* type_name(const Json& value);
// Length of the valid UTF-8 sequence starting at s[i] (overlong forms, surrogates and code points
// past U+10FFFF are invalid), or 0 when there is none.
std::size_t utf8_sequence_length(std::string_view s, std::size_t i);
// Number of Unicode code points of a UTF-8 string (the parser has checked the encoding).
std::size_t utf8_length(std::string_view s);
// `s` in double quotes, JSON-escaped, cut after `max_chars` code points.
std::string quote(std::string_view s, std::size_t max_chars = 40);

// Checks the limits, then parses. On failure records the one issue (limits and syntax stop at once)
// and returns nothing. Duplicate keys are recorded as errors and the parse goes on.
std::optional<Json> parse_document(std::string_view text, Issues& issues);

// `text` parsed as a document whose root is an object, its keys outside `known` warned of; nullopt
// when it is not (the issues say why).
std::optional<Json> parse_object_document(std::string_view text,
                                          std::initializer_list<std::string_view> known,
                                          Issues& issues);
// A document's header: "$schema" (any string, optional) and "format", which must be `format`.
void read_format_header(const Json& root, std::string_view format, Issues& issues);
// `result` with the closed issues moved into its errors and warnings: a reader's last step.
template <class Result>
Result take_issues(Result& result, Issues& issues) {
  close_issues(issues);
  result.errors = std::move(issues.errors);
  result.warnings = std::move(issues.warnings);
  return std::move(result);
}

// What a reader read, or InputError with its errors: the parse_* functions' last step.
template <class T>
T read_or_throw(std::optional<T>& value, std::vector<InputIssue>& errors) {
  if (!value) throw InputError(std::move(errors));
  return std::move(*value);
}

// Records "must be an object, got array" and returns false when `value` is not an object.
bool expect_object(const Json& value, const std::string& path, Issues& issues);
// Warns "unknown key, ignored" for every key of `object` outside `known`.
void warn_unknown_keys(const Json& object, const std::string& path,
                       std::initializer_list<std::string_view> known, Issues& issues);
// Records "unknown key (the <what> are a, b, ...)" for every key of `object` outside `known`: for
// documents where a misspelt key would otherwise be silently ignored.
void refuse_unknown_keys(const Json& object, const std::string& path,
                         std::initializer_list<std::string_view> known, std::string_view what,
                         Issues& issues);
// A bound as a person writes it in a message: 30, not 30.0 (%g).
std::string bound_text(double x);
// The member `key` of an object, or nullptr. A required one that is absent is recorded.
const Json* required_member(const Json& object, std::string_view key, const std::string& path,
                            Issues& issues);
const Json* optional_member(const Json& object, std::string_view key);

enum class Sign { Any, Positive, NonNegative };
// A finite number, > 0 or >= 0 when `sign` says so. A broken sign rule reads
// "<what> must be > 0 (got -1)", with the value as the document wrote it.
std::optional<double> read_number(const Json& value, const std::string& path, Issues& issues,
                                  Sign sign = Sign::Any, std::string_view what = {});
// read_number's number held to at most `hi` and, when `lo` is given, to at least `lo` (more than
// `lo` when `open_low`): "must be from 0 to 1 (got 2)", "must be > 0 and at most 1 (got 0)" or
// "must be at most 5 (got 6)".
std::optional<double> read_number_within(const Json& value, const std::string& path, Issues& issues,
                                         Sign sign, std::optional<double> lo, double hi,
                                         bool open_low = false);
// An integer written without fraction or exponent, in [lo, hi].
std::optional<std::int64_t> read_integer(const Json& value, const std::string& path, Issues& issues,
                                         std::int64_t lo, std::int64_t hi);
// An unsigned 64-bit integer written without fraction or exponent.
std::optional<std::uint64_t> read_unsigned(const Json& value, const std::string& path,
                                           Issues& issues);
// true or false: `must be true or false, got number`.
std::optional<bool> read_boolean(const Json& value, const std::string& path, Issues& issues);
// A string of min_chars to max_chars code points.
std::optional<std::string> read_string(const Json& value, const std::string& path, Issues& issues,
                                       std::size_t min_chars, std::size_t max_chars);

// One of `choices`, as its index: `must be "same" or "above" (got "below")`.
std::optional<std::size_t> read_choice(const Json& value, const std::string& path, Issues& issues,
                                       std::initializer_list<std::string_view> choices);
std::optional<std::size_t> read_choice(const Json& value, const std::string& path, Issues& issues,
                                       std::span<const std::string_view> choices);

// "must have exactly 2 entries" or "must have 3 to 1000 vertices".
std::string count_rule(std::size_t min, std::size_t max, std::string_view noun);
// The array, when `value` is one; otherwise records the type error.
const Json::array_t* expect_array(const Json& value, const std::string& path, Issues& issues);
// The array, when `value` is one with min to max entries (counted before anything is iterated).
const Json::array_t* read_array(const Json& value, const std::string& path, Issues& issues,
                                std::size_t min, std::size_t max, std::string_view noun);
// An array of min to max finite numbers; every bad entry is recorded.
std::optional<std::vector<double>> read_numbers(const Json& value, const std::string& path,
                                                Issues& issues, std::size_t min, std::size_t max);
// A point [x, y] of finite numbers.
std::optional<Vec2> read_point(const Json& value, const std::string& path, Issues& issues);

// What reading a configuration needs to know of an arm.
struct ArmJoints {
  std::optional<std::size_t> joints;  // unknown when the scene's link list was itself bad
  std::string name;
};
// {object: [x, y, theta], arms: [q1, q2]}, each q with as many values as its arm has joints:
// the start and goal of a scene and the waypoints of a plan.
void read_config(const Json& value, const std::string& path, const std::array<ArmJoints, 2>& arms,
                 Issues& issues, Config& out);
OrderedJson config_to_json(const Config& c);

// Pretty text for people: containers of scalars and short arrays stay on one line. A negative
// indent gives the most compact text.
std::string dump_pretty(const OrderedJson& value, int indent);
// One line with a space after each comma and colon.
std::string dump_inline(const OrderedJson& value);
// A scalar's shortest exact text (null for what JSON cannot hold); a string escaped.
std::string dump_scalar(const OrderedJson& value);

}  // namespace dualarm::json_util
