#include "json_util.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <utility>

namespace dualarm::json_util {

namespace {

constexpr std::size_t kMaxTokenChars = 40;     // of a bad token quoted in a message
constexpr std::size_t kMaxDetailBytes = 200;   // of the parser's own description
constexpr std::size_t kPrettyLineChars = 100;  // a container fits on one line up to this column

bool is_word(std::string_view key) {
  if (key.empty()) return false;
  const auto word_char = [](char c, bool first) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '$' ||
           (!first && c >= '0' && c <= '9');
  };
  if (!word_char(key[0], true)) return false;
  return std::all_of(key.begin() + 1, key.end(), [&](char c) { return word_char(c, false); });
}

// Messages end up in JSON answers, so they must be valid UTF-8 even when the input was not.
std::string valid_utf8(std::string_view s, std::size_t max_bytes) {
  std::string out;
  std::size_t i = 0;
  while (i < s.size()) {
    const std::size_t n = utf8_sequence_length(s, i);
    if (out.size() + std::max<std::size_t>(n, 1) > max_bytes) {
      out += "...";
      break;
    }
    if (n == 0) {
      out += '?';
      ++i;
    } else {
      out.append(s.substr(i, n));
      i += n;
    }
  }
  return out;
}

// Builds the tree from parser events while knowing where it is, so that a number overflow and a
// duplicate key can be reported with their JSON path.
class TreeBuilder {
 public:
  TreeBuilder(std::string_view text, Issues& issues) : text_(text), issues_(issues) {}

  Json root;

  bool null() { return add(Json(nullptr)); }
  bool boolean(bool b) { return add(Json(b)); }
  bool number_integer(Json::number_integer_t v) { return add(Json(v)); }
  bool number_unsigned(Json::number_unsigned_t v) { return add(Json(v)); }
  bool number_float(Json::number_float_t v, const Json::string_t& /*text*/) { return add(Json(v)); }
  bool string(Json::string_t& s) { return add(Json(std::move(s))); }
  bool binary(Json::binary_t& b) { return add(Json(std::move(b))); }

  bool start_object(std::size_t /*elements*/) {
    stack_.push_back({open(Json::value_t::object), {}});
    return true;
  }
  bool key(Json::string_t& k) {
    Frame& top = stack_.back();
    if (top.node->contains(k))
      add_error(issues_, key_path(current_path(false), k), "duplicate key");
    top.key = std::move(k);
    return true;
  }
  bool end_object() {
    stack_.pop_back();
    return true;
  }
  bool start_array(std::size_t /*elements*/) {
    stack_.push_back({open(Json::value_t::array), {}});
    return true;
  }
  bool end_array() {
    stack_.pop_back();
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token, const Json::exception& ex) {
    if (ex.id == 406) {
      // A number too large for a double, like 1e400.
      add_error(issues_, current_path(true),
                "must be a finite number (got " + valid_utf8(last_token, kMaxTokenChars) + ")");
      return false;
    }
    add_error(issues_, "", "not valid JSON: " + describe(ex) + " " + where(position));
    return false;
  }

 private:
  struct Frame {
    Json* node = nullptr;
    std::string key;  // of the member being read, for objects
  };

  Json& slot() {
    if (stack_.empty()) return root;
    Frame& top = stack_.back();
    if (top.node->is_array()) {
      top.node->push_back(nullptr);
      return top.node->back();
    }
    return (*top.node)[top.key];
  }
  bool add(Json&& value) {
    slot() = std::move(value);
    return true;
  }
  // Elements of an open container stay put: its parent grows only after it is closed.
  Json* open(Json::value_t type) {
    Json& s = slot();
    s = Json(type);
    return &s;
  }

  // The path of the value being read; `inside_top` is false for a key of the innermost object.
  std::string current_path(bool inside_top) const {
    std::string path;
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      const Frame& f = stack_[i];
      const bool top = i + 1 == stack_.size();
      if (top && !inside_top) break;
      if (f.node->is_array()) {
        // An open child is the last element; at the top the value is the next one.
        const std::size_t n = f.node->size();
        path = index_path(path, top ? n : n - 1);
      } else {
        path = key_path(path, f.key);
      }
    }
    return path;
  }

  static std::string describe(const Json::exception& ex) {
    // "[json.exception.parse_error.101] parse error at line 1, column 4: syntax error ..."
    std::string_view what = ex.what();
    const std::size_t at = what.find("parse error");
    const std::size_t colon = at == std::string_view::npos ? at : what.find(": ", at);
    if (colon != std::string_view::npos) {
      what.remove_prefix(colon + 2);
    } else if (const std::size_t bracket = what.find("] "); bracket != std::string_view::npos) {
      what.remove_prefix(bracket + 2);
    }
    return valid_utf8(what, kMaxDetailBytes);
  }

  // The parser counts the character it failed on, so the error is at position - 1.
  std::string where(std::size_t position) const {
    const std::size_t at = std::min(position > 0 ? position - 1 : 0, text_.size());
    const std::string_view before = text_.substr(0, at);
    const std::size_t line =
        1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
    const std::size_t line_start = before.rfind('\n');
    const std::size_t column = line_start == std::string_view::npos ? at + 1 : at - line_start;
    return "at line " + std::to_string(line) + ", column " + std::to_string(column);
  }

  std::string_view text_;
  Issues& issues_;
  std::vector<Frame> stack_;
};

bool write_inline(const OrderedJson& value, std::string& out, std::size_t budget);

// The members of `value` (an object or an array) in their brackets, `separator` between them and
// each key followed by `colon`; each value by `write`, whose false stops the text there.
template <class Write>
bool write_children(const OrderedJson& value, std::string& out, std::string_view separator,
                    std::string_view colon, Write write) {
  const bool object = value.is_object();
  out += object ? '{' : '[';
  bool first = true;
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (!first) out += separator;
    first = false;
    if (object) {
      out += dump_scalar(OrderedJson(it.key()));
      out += colon;
    }
    if (!write(it.value())) return false;
  }
  out += object ? '}' : ']';
  return true;
}

bool write_inline_children(const OrderedJson& value, std::string& out, std::size_t budget) {
  const auto child = [&](const OrderedJson& v) {
    return out.size() <= budget && write_inline(v, out, budget);
  };
  return write_children(value, out, ", ", ": ", child) && out.size() <= budget;
}

// One-line text of `value`, false as soon as it grows past `budget` characters.
bool write_inline(const OrderedJson& value, std::string& out, std::size_t budget) {
  if (!value.is_structured()) {
    out += dump_scalar(value);
    return out.size() <= budget;
  }
  return write_inline_children(value, out, budget);
}

void write_compact(const OrderedJson& value, std::string& out) {
  if (!value.is_structured()) {
    out += dump_scalar(value);
    return;
  }
  write_children(value, out, ",", ":", [&](const OrderedJson& v) {
    write_compact(v, out);
    return true;
  });
}

void write_pretty(const OrderedJson& value, std::size_t indent, std::size_t column,
                  std::size_t level, std::string& out) {
  if (!value.is_structured() || value.empty()) {
    out += value.is_structured() ? (value.is_object() ? "{}" : "[]") : dump_scalar(value);
    return;
  }
  std::string line;
  const std::size_t budget = kPrettyLineChars > column + 20 ? kPrettyLineChars - column : 20;
  if (write_inline(value, line, budget)) {
    out += line;
    return;
  }
  const bool object = value.is_object();
  const std::string pad((level + 1) * indent, ' ');
  out += object ? "{\n" : "[\n";
  bool first = true;
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (!first) out += ",\n";
    first = false;
    out += pad;
    std::size_t col = pad.size();
    if (object) {
      const std::string key = dump_scalar(OrderedJson(it.key())) + ": ";
      out += key;
      col += key.size();
    }
    write_pretty(it.value(), indent, col, level + 1, out);
  }
  out += '\n';
  out += std::string(level * indent, ' ');
  out += object ? '}' : ']';
}

}  // namespace

std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  std::size_t n = 0;
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF)
    n = 2;
  else if (c >= 0xE0 && c <= 0xEF)
    n = 3;
  else if (c >= 0xF0 && c <= 0xF4)
    n = 4;
  else
    return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  }
  // Overlong forms, surrogates and code points past U+10FFFF.
  const unsigned char c1 = byte(i + 1);
  if (c == 0xE0 && c1 < 0xA0) return 0;
  if (c == 0xED && c1 >= 0xA0) return 0;
  if (c == 0xF0 && c1 < 0x90) return 0;
  if (c == 0xF4 && c1 >= 0x90) return 0;
  return n;
}

void add_error(Issues& issues, std::string path, std::string message) {
  if (issues.errors.size() >= kMaxIssues) {
    ++issues.dropped_errors;
    return;
  }
  issues.errors.push_back({std::move(path), std::move(message)});
}

void add_warning(Issues& issues, std::string path, std::string message) {
  if (issues.warnings.size() >= kMaxIssues) {
    ++issues.dropped_warnings;
    return;
  }
  issues.warnings.push_back({std::move(path), std::move(message)});
}

bool has_errors(const Issues& issues) {
  return !issues.errors.empty() || issues.dropped_errors > 0;
}

std::optional<Json> parse_object_document(std::string_view text,
                                          std::initializer_list<std::string_view> known,
                                          Issues& issues) {
  std::optional<Json> doc = parse_document(text, issues);
  if (!doc || !expect_object(*doc, "", issues)) return std::nullopt;
  warn_unknown_keys(*doc, "", known, issues);
  return doc;
}

void read_format_header(const Json& root, std::string_view format, Issues& issues) {
  if (const Json* schema = optional_member(root, "$schema")) {
    read_string(*schema, "$schema", issues, 0, kUnlimited);
  }
  if (const Json* f = required_member(root, "format", "", issues)) {
    read_choice(*f, "format", issues, {format});
  }
}

void close_issues(Issues& issues) {
  if (issues.dropped_errors > 0) {
    issues.errors.push_back({"", std::to_string(issues.dropped_errors) + " more errors not shown"});
    issues.dropped_errors = 0;
  }
  if (issues.dropped_warnings > 0) {
    issues.warnings.push_back(
        {"", std::to_string(issues.dropped_warnings) + " more warnings not shown"});
    issues.dropped_warnings = 0;
  }
}

std::string key_path(std::string_view parent, std::string_view key) {
  std::string path(parent);
  if (is_word(key)) {
    if (!path.empty()) path += '.';
    path += key;
  } else {
    path += '[' + quote(key) + ']';
  }
  return path;
}

std::string index_path(std::string_view parent, std::size_t index) {
  return std::string(parent) + '[' + std::to_string(index) + ']';
}

std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  // The library writes the shortest text that reads back to the same double.
  return Json(x).dump();
}

std::string format_value(const Json& value) {
  constexpr std::size_t kMaxShownEntries = 8;
  switch (value.type()) {
    case Json::value_t::string:
      return quote(value.get_ref<const std::string&>());
    case Json::value_t::number_float:
      return format_number(value.get<double>());
    case Json::value_t::array:
    case Json::value_t::object: {
      const bool object = value.is_object();
      const bool flat =
          std::none_of(value.begin(), value.end(), [](const Json& v) { return v.is_structured(); });
      if (!flat || value.size() > kMaxShownEntries) {
        return std::string(object ? "an object of " : "an array of ") +
               std::to_string(value.size()) + (object ? " keys" : " entries");
      }
      std::string out = object ? "{" : "[";
      bool first = true;
      for (auto it = value.begin(); it != value.end(); ++it) {
        if (!first) out += ", ";
        first = false;
        if (object) out += quote(it.key()) + ": ";
        out += format_value(it.value());
      }
      return out + (object ? "}" : "]");
    }
    default:
      return value.dump();
  }
}

const char* type_name(const Json& value) {
  return value.type_name();
}

std::size_t utf8_length(std::string_view s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

std::string quote(std::string_view s, std::size_t max_chars) {
  std::size_t end = 0;
  std::size_t chars = 0;
  while (end < s.size() && chars < max_chars) {
    end += std::max<std::size_t>(utf8_sequence_length(s, end), 1);
    ++chars;
  }
  end = std::min(end, s.size());
  std::string cut(s.substr(0, end));
  if (end < s.size()) cut += "...";
  return dump_scalar(OrderedJson(std::move(cut)));
}

std::optional<Json> parse_document(std::string_view text, Issues& issues) {
  if (const auto limit = check_document_limits(text)) {
    add_error(issues, limit->path, limit->message);
    return std::nullopt;
  }
  TreeBuilder builder(text, issues);
  const char* first = text.data();
  if (!Json::sax_parse(first, first + text.size(), &builder)) return std::nullopt;
  return std::move(builder.root);
}

bool expect_object(const Json& value, const std::string& path, Issues& issues) {
  if (value.is_object()) return true;
  add_error(issues, path, std::string("must be an object, got ") + type_name(value));
  return false;
}

void warn_unknown_keys(const Json& object, const std::string& path,
                       std::initializer_list<std::string_view> known, Issues& issues) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (std::find(known.begin(), known.end(), it.key()) == known.end()) {
      add_warning(issues, key_path(path, it.key()), "unknown key, ignored");
    }
  }
}

void refuse_unknown_keys(const Json& object, const std::string& path,
                         std::initializer_list<std::string_view> known, std::string_view what,
                         Issues& issues) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (std::find(known.begin(), known.end(), it.key()) != known.end()) continue;
    std::string names;
    for (const std::string_view key : known) {
      if (!names.empty()) names += ", ";
      names += key;
    }
    add_error(issues, key_path(path, it.key()),
              "unknown key (the " + std::string(what) + " are " + names + ")");
  }
}

std::string bound_text(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

const Json* required_member(const Json& object, std::string_view key, const std::string& path,
                            Issues& issues) {
  const Json* member = optional_member(object, key);
  if (member == nullptr) add_error(issues, key_path(path, key), "required key is missing");
  return member;
}

const Json* optional_member(const Json& object, std::string_view key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

std::optional<double> read_number(const Json& value, const std::string& path, Issues& issues,
                                  Sign sign, std::string_view what) {
  if (!value.is_number()) {
    add_error(issues, path, std::string("must be a number, got ") + type_name(value));
    return std::nullopt;
  }
  const double x = value.get<double>();
  if (!std::isfinite(x)) {
    add_error(issues, path, "must be a finite number (got " + format_number(x) + ")");
    return std::nullopt;
  }
  const bool ok = sign == Sign::Any || (sign == Sign::Positive ? x > 0.0 : x >= 0.0);
  if (!ok) {
    std::string rule(what);
    if (!rule.empty()) rule += ' ';
    rule += sign == Sign::Positive ? "must be > 0" : "must be >= 0";
    add_error(issues, path, rule + " (got " + format_value(value) + ")");
    return std::nullopt;
  }
  return x;
}

std::optional<double> read_number_within(const Json& value, const std::string& path, Issues& issues,
                                         Sign sign, std::optional<double> lo, double hi,
                                         bool open_low) {
  const std::optional<double> x = read_number(value, path, issues, sign);
  if (!x) return std::nullopt;
  const bool below = lo && (open_low ? *x <= *lo : *x < *lo);
  if (!below && *x <= hi) return x;
  std::string rule;
  if (!lo) {
    rule = "must be at most ";
  } else if (open_low) {
    rule = "must be > " + bound_text(*lo) + " and at most ";
  } else {
    rule = "must be from " + bound_text(*lo) + " to ";
  }
  add_error(issues, path, rule + bound_text(hi) + " (got " + format_value(value) + ")");
  return std::nullopt;
}

std::optional<std::int64_t> read_integer(const Json& value, const std::string& path, Issues& issues,
                                         std::int64_t lo, std::int64_t hi) {
  const std::string range = hi == lo + 1
                                ? std::to_string(lo) + " or " + std::to_string(hi)
                                : "from " + std::to_string(lo) + " to " + std::to_string(hi);
  if (!value.is_number()) {
    add_error(issues, path, std::string("must be an integer, got ") + type_name(value));
    return std::nullopt;
  }
  if (value.is_number_float()) {
    add_error(issues, path, "must be an integer (got " + format_value(value) + ")");
    return std::nullopt;
  }
  // Unsigned values past the signed range are out of [lo, hi] anyway.
  const bool too_big = value.is_number_unsigned() &&
                       value.get<std::uint64_t>() >
                           static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  const std::int64_t v =
      too_big ? std::numeric_limits<std::int64_t>::max() : value.get<std::int64_t>();
  if (too_big || v < lo || v > hi) {
    add_error(issues, path, "must be " + range + " (got " + value.dump() + ")");
    return std::nullopt;
  }
  return v;
}

std::optional<bool> read_boolean(const Json& value, const std::string& path, Issues& issues) {
  if (value.is_boolean()) return value.get<bool>();
  add_error(issues, path, std::string("must be true or false, got ") + type_name(value));
  return std::nullopt;
}

std::optional<std::uint64_t> read_unsigned(const Json& value, const std::string& path,
                                           Issues& issues) {
  constexpr const char* kRule = "must be an unsigned 64-bit integer";
  if (!value.is_number()) {
    add_error(issues, path, std::string(kRule) + ", got " + type_name(value));
    return std::nullopt;
  }
  if (value.is_number_float() || (!value.is_number_unsigned() && value.get<std::int64_t>() < 0)) {
    add_error(issues, path, std::string(kRule) + " (got " + format_value(value) + ")");
    return std::nullopt;
  }
  return value.get<std::uint64_t>();
}

std::optional<std::string> read_string(const Json& value, const std::string& path, Issues& issues,
                                       std::size_t min_chars, std::size_t max_chars) {
  if (!value.is_string()) {
    add_error(issues, path, std::string("must be a string, got ") + type_name(value));
    return std::nullopt;
  }
  const std::string& s = value.get_ref<const std::string&>();
  const std::size_t n = utf8_length(s);
  if (n < min_chars || n > max_chars) {
    const std::string rule = min_chars == 0 ? "must be at most " + std::to_string(max_chars)
                                            : "must be " + std::to_string(min_chars) + " to " +
                                                  std::to_string(max_chars);
    add_error(issues, path, rule + " characters (got " + std::to_string(n) + ")");
    return std::nullopt;
  }
  return s;
}

std::optional<std::size_t> read_choice(const Json& value, const std::string& path, Issues& issues,
                                       std::initializer_list<std::string_view> choices) {
  return read_choice(value, path, issues, std::span(choices.begin(), choices.size()));
}

std::optional<std::size_t> read_choice(const Json& value, const std::string& path, Issues& issues,
                                       std::span<const std::string_view> choices) {
  std::string rule = "must be ";
  std::size_t k = 0;
  for (const std::string_view choice : choices) {
    if (k > 0) rule += k + 1 == choices.size() ? (choices.size() > 2 ? ", or " : " or ") : ", ";
    rule += quote(choice);
    ++k;
  }
  if (!value.is_string()) {
    add_error(issues, path, rule + ", got " + type_name(value));
    return std::nullopt;
  }
  const std::string& s = value.get_ref<const std::string&>();
  const auto it = std::find(choices.begin(), choices.end(), s);
  if (it == choices.end()) {
    add_error(issues, path, rule + " (got " + quote(s) + ")");
    return std::nullopt;
  }
  return static_cast<std::size_t>(it - choices.begin());
}

std::string count_rule(std::size_t min, std::size_t max, std::string_view noun) {
  const std::string n(noun);
  if (min == max) return "must have exactly " + std::to_string(min) + " " + n;
  if (max == std::numeric_limits<std::size_t>::max()) {
    return "must have at least " + std::to_string(min) + " " + n;
  }
  if (min == 0) return "must have at most " + std::to_string(max) + " " + n;
  return "must have " + std::to_string(min) + " to " + std::to_string(max) + " " + n;
}

const Json::array_t* expect_array(const Json& value, const std::string& path, Issues& issues) {
  if (value.is_array()) return value.get_ptr<const Json::array_t*>();
  add_error(issues, path, std::string("must be an array, got ") + type_name(value));
  return nullptr;
}

const Json::array_t* read_array(const Json& value, const std::string& path, Issues& issues,
                                std::size_t min, std::size_t max, std::string_view noun) {
  const Json::array_t* array = expect_array(value, path, issues);
  if (array == nullptr) return nullptr;
  if (array->size() < min || array->size() > max) {
    add_error(issues, path,
              count_rule(min, max, noun) + " (got " + std::to_string(array->size()) + ")");
    return nullptr;
  }
  return array;
}

std::optional<std::vector<double>> read_numbers(const Json& value, const std::string& path,
                                                Issues& issues, std::size_t min, std::size_t max) {
  const Json::array_t* array = read_array(value, path, issues, min, max, "values");
  if (array == nullptr) return std::nullopt;
  std::vector<double> out;
  out.reserve(array->size());
  bool ok = true;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const auto x = read_number((*array)[i], index_path(path, i), issues);
    ok = ok && x.has_value();
    out.push_back(x.value_or(0.0));
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<Vec2> read_point(const Json& value, const std::string& path, Issues& issues) {
  const auto xy = read_numbers(value, path, issues, 2, 2);
  if (!xy) return std::nullopt;
  return Vec2{(*xy)[0], (*xy)[1]};
}

void read_config(const Json& value, const std::string& path, const std::array<ArmJoints, 2>& arms,
                 Issues& issues, Config& out) {
  if (!expect_object(value, path, issues)) return;
  warn_unknown_keys(value, path, {"object", "arms"}, issues);

  if (const Json* object = required_member(value, "object", path, issues)) {
    const std::string object_path = path + ".object";
    const Json::array_t* pose =
        read_array(*object, object_path, issues, 3, 3, "values [x, y, theta]");
    if (pose != nullptr) {
      const auto x = read_number((*pose)[0], index_path(object_path, 0), issues);
      const auto y = read_number((*pose)[1], index_path(object_path, 1), issues);
      const auto theta = read_number((*pose)[2], index_path(object_path, 2), issues);
      out.object = {x.value_or(0.0), y.value_or(0.0), theta.value_or(0.0)};
    }
  }

  const Json* arms_json = required_member(value, "arms", path, issues);
  if (arms_json == nullptr) return;
  const std::string arms_path = path + ".arms";
  const Json::array_t* list = read_array(*arms_json, arms_path, issues, 2, 2, "entries");
  if (list == nullptr) return;
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string arm_path = index_path(arms_path, i);
    const Json::array_t* q = expect_array((*list)[i], arm_path, issues);
    if (q == nullptr) continue;
    const std::optional<std::size_t> n = arms[i].joints;
    if (n && q->size() != *n) {
      add_error(issues, arm_path,
                count_rule(*n, *n, "values") + ", one per joint of arm '" + arms[i].name +
                    "' (got " + std::to_string(q->size()) + ")");
      continue;
    }
    if (q->size() > kMaxLinks) continue;  // more than any arm has: its link list is wrong already
    if (auto values = read_numbers(*q, arm_path, issues, 0, kMaxLinks)) {
      out.arms[i] = std::move(*values);
    }
  }
}

OrderedJson config_to_json(const Config& c) {
  return {{"object", {c.object.x, c.object.y, c.object.theta}},
          {"arms", OrderedJson::array({OrderedJson(c.arms[0]), OrderedJson(c.arms[1])})}};
}

// Shortest text that reads back to the same double; null for a value JSON cannot hold (inf, nan),
// so that a bad scene built in code gives a document that is rejected, not one that cannot be read.
std::string dump_scalar(const OrderedJson& value) {
  return value.dump(-1, ' ', false, nlohmann::detail::error_handler_t::replace);
}

std::string dump_inline(const OrderedJson& value) {
  std::string out;
  write_inline(value, out, std::string::npos);
  return out;
}

std::string dump_pretty(const OrderedJson& value, int indent) {
  std::string out;
  if (indent < 0) {
    write_compact(value, out);
  } else {
    write_pretty(value, static_cast<std::size_t>(indent), 0, 0, out);
  }
  return out;
}

}  // namespace dualarm::json_util
