#include "dualarm/link.h"

#include "../data/links/link_vectors.h"
#include "dualarm/api.h"
#include "dualarm/scene_io.h"
#include "support.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#if DUALARM_LINK_DECODER
#include <zlib.h>
#endif

using namespace dualarm;
using Catch::Matchers::StartsWith;

namespace {

constexpr const char* kBase = "http://127.0.0.1:8080/";

nlohmann::ordered_json vectors() {
  return nlohmann::ordered_json::parse(test::read_repo_file("tests/data/links/vectors.json"))
      .at("vectors");
}

std::string vector_scene(const nlohmann::ordered_json& v) {
  return link_vectors::scene_text(v, DUALARM_SOURCE_DIR);
}

// The message of the InputError that `f` throws.
template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const InputError& error) {
    return error.what();
  }
  FAIL("expected an InputError");
  return "";
}

std::string framed(std::string_view settings, std::string_view scene) {
  return std::string(kLinkHeader) + "\n" + std::string(settings) + "\n" + std::string(scene);
}

// The token of the parse that starts at byte `at`.
LzToken token_at(const std::vector<LzToken>& tokens, std::size_t at) {
  std::size_t pos = 0;
  for (const LzToken& t : tokens) {
    if (pos == at) return t;
    pos += t.length == 0 ? 1 : t.length;
  }
  FAIL("no token starts at " << at);
  return {};
}

std::size_t parsed_size(const std::vector<LzToken>& tokens) {
  std::size_t n = 0;
  for (const LzToken& t : tokens) n += t.length == 0 ? 1 : t.length;
  return n;
}

#if DUALARM_LINK_DECODER

// A text of `n` bytes over a small alphabet, so that it has many matches of every length.
std::string small_alphabet_text(std::size_t n, std::uint64_t seed, int letters) {
  test::TestRandom random{seed};
  std::string text;
  for (std::size_t k = 0; k < n; ++k) {
    text += static_cast<char>('a' + static_cast<int>(random.uniform(0.0, letters)));
  }
  return text;
}

// zlib's own raw DEFLATE, at a level: 0 gives stored blocks, 1 to 9 fixed and dynamic ones.
std::string zlib_deflate(std::string_view bytes, int level) {
  z_stream z{};
  REQUIRE(deflateInit2(&z, level, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) == Z_OK);
  std::string out(deflateBound(&z, static_cast<uLong>(bytes.size())), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int status = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  REQUIRE(status == Z_STREAM_END);
  return out;
}

std::string inflate_all(std::string_view deflated) {
  z_stream z{};
  REQUIRE(inflateInit2(&z, -15) == Z_OK);
  std::string out;
  char chunk[65536];
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(deflated.data()));
  z.avail_in = static_cast<uInt>(deflated.size());
  int status = Z_OK;
  while (status == Z_OK) {
    z.next_out = reinterpret_cast<Bytef*>(chunk);
    z.avail_out = sizeof chunk;
    status = inflate(&z, Z_NO_FLUSH);
    out.append(chunk, sizeof chunk - z.avail_out);
  }
  const bool whole = status == Z_STREAM_END && z.avail_in == 0;
  inflateEnd(&z);
  REQUIRE(whole);
  return out;
}

std::string link_of_deflated(std::string_view deflated) {
  return std::string(kBase) + std::string(kLinkFragment) + base64url_encode(deflated);
}

#endif

}  // namespace

TEST_CASE("the C++ encoder gives the link of every shared vector", "[link]") {
  for (const auto& v : vectors()) {
    INFO(v.at("name").get<std::string>());
    CHECK(encode_link(vector_scene(v), v.at("settings_text").get<std::string>(),
                      v.at("base").get<std::string>()) == v.at("link").get<std::string>());
  }
}

TEST_CASE("the vectors cover the bundled scenes, names beyond ASCII and long repetitive text",
          "[link]") {
  const auto all = vectors();
  std::vector<std::string> files;
  bool non_ascii = false;
  bool long_text = false;
  for (const auto& v : all) {
    if (v.contains("scene_file")) files.push_back(v.at("scene_file").get<std::string>());
    const std::string scene = vector_scene(v);
    non_ascii = non_ascii || std::any_of(scene.begin(), scene.end(), [](char c) {
                  return static_cast<unsigned char>(c) > 0x7F;
                });
    long_text = long_text || scene.size() > 100000;
  }
  for (const char* name :
       {"figure-1", "figure-2", "figure-3", "figure-4", "figure-5", "p1-half-turn", "p1-wall"}) {
    CHECK(std::count(files.begin(), files.end(), std::string("scenes/") + name + ".json") >= 1);
  }
  CHECK(non_ascii);
  CHECK(long_text);
}

TEST_CASE("the long vector's parse has matches of 258 bytes one, two and 32760 bytes back",
          "[link]") {
  for (const auto& v : vectors()) {
    if (!v.contains("scene_pieces")) continue;
    const std::string text = framed(v.at("settings_text").get<std::string>(), vector_scene(v));
    const std::vector<LzToken> tokens = lz77_tokens(text);
    REQUIRE(parsed_size(tokens) == text.size());
    std::vector<std::uint16_t> distances_of_258;
    std::uint16_t farthest = 0;
    for (const LzToken& t : tokens) {
      if (t.length == 258) distances_of_258.push_back(t.distance);
      farthest = std::max(farthest, t.distance);
    }
    const auto has = [&](std::uint16_t d) {
      return std::find(distances_of_258.begin(), distances_of_258.end(), d) !=
             distances_of_258.end();
    };
    CHECK(has(1));
    CHECK(has(2));
    CHECK(has(32760));
    CHECK(farthest <= 32768);
  }
}

TEST_CASE("a match reaches exactly 32768 bytes back and never further", "[link]") {
  // letters that do not repeat, then their first 300 again: only a match that far back is long
  const auto longest_match = [](const std::string& text) {
    LzToken best;
    for (const LzToken& t : lz77_tokens(text)) {
      if (t.length > best.length) best = t;
    }
    return best;
  };
  const std::string at_window = link_vectors::letters(32768, 7);
  const LzToken far = longest_match(at_window + at_window.substr(0, 300));
  CHECK(far.length == 258);
  CHECK(far.distance == 32768);

  const std::string past_window = link_vectors::letters(32769, 7);
  const LzToken near = longest_match(past_window + past_window.substr(0, 300));
  CHECK(near.length < 20);
  CHECK(near.distance <= 32768);
}

TEST_CASE("of equally long matches the encoder takes the nearest", "[link]") {
  // "abc" at the end matches 4 and 8 bytes back, both 3 bytes long
  const std::vector<LzToken> tokens = lz77_tokens("abcXabcYabc");
  const LzToken last = token_at(tokens, 8);
  CHECK(last.length == 3);
  CHECK(last.distance == 4);
  // the parse is greedy: the second "abc" is already a match, 4 back
  CHECK(token_at(tokens, 4).distance == 4);
}

TEST_CASE("the encoder writes one final block of fixed Huffman codes", "[link]") {
  for (const std::string& text : {std::string(), std::string("a"), framed("{}", "{}")}) {
    const std::string d = deflate_fixed(text);
    REQUIRE_FALSE(d.empty());
    CHECK((static_cast<unsigned char>(d[0]) & 7u) == 3u);  // BFINAL 1, BTYPE 01
  }
  // an empty input is the end-of-block code alone: 3 header bits and 7 zero bits
  CHECK(deflate_fixed("") == std::string("\x03\x00", 2));
}

TEST_CASE("base64url follows RFC 4648 section 5 without padding", "[link]") {
  const std::vector<std::pair<std::string, std::string>> table = {
      {"", ""},
      {"f", "Zg"},
      {"fo", "Zm8"},
      {"foo", "Zm9v"},
      {"foob", "Zm9vYg"},
      {"fooba", "Zm9vYmE"},
      {"foobar", "Zm9vYmFy"},
      {"\xfb\xff", "-_8"},
      {std::string("\x00\x10\x83", 3), "ABCD"}};
  for (const auto& [bytes, text] : table) {
    CHECK(base64url_encode(bytes) == text);
    CHECK(base64url_decode(text) == bytes);
  }
}

TEST_CASE("base64url refuses a character outside its alphabet, by its place", "[link]") {
  const auto refused = [](const std::string& text) {
    return message_of([&] { base64url_decode(text); });
  };
  CHECK(refused("Zm9v%") == "link: the payload is not base64url (character 5 is '%')");
  CHECK(refused("Zm9v+/") == "link: the payload is not base64url (character 5 is '+')");
  CHECK(refused("Zm9vYg==") == "link: the payload is not base64url (character 7 is '=')");
  CHECK(refused("Zm9 v") == "link: the payload is not base64url (character 4 is U+0020)");
  CHECK(refused("Zm\xc3\xa9") == "link: the payload is not base64url (character 3 is U+00E9)");
  CHECK(refused("Zm\xf0\x9f\xa6\xbe") ==
        "link: the payload is not base64url (character 3 is U+1F9BE)");
  CHECK(refused("Zm\xff") ==
        "link: the payload is not base64url (character 3 is the byte 0xFF, not UTF-8)");
  CHECK(refused("Zm9vY") ==
        "link: the payload is not base64url (its length, 5 characters, cannot be whole bytes)");
}

TEST_CASE("the encoder refuses what no decoder would open", "[link]") {
  CHECK(message_of([] { encode_link("{}", "{}", "http://x/#top"); }) ==
        "link: the base must not hold a '#'");
  CHECK(message_of([] { encode_link("{}", "{\n}", kBase); }) ==
        "link: the settings must be one line (they hold a line break)");
  CHECK(message_of([] { encode_link("{}", std::string(4097, ' '), kBase); }) ==
        "link: the settings are longer than 4096 bytes (got 4097)");
  CHECK_NOTHROW(encode_link("{}", std::string(4096, ' '), kBase));
  CHECK(message_of([] { encode_link("{\"name\": \"\xff\"}", "{}", kBase); }) ==
        "link: the text is not UTF-8");
  CHECK(message_of([] { encode_link("{}", "\xed\xa0\x80", kBase); }) ==  // a surrogate
        "link: the text is not UTF-8");
  const std::string huge(kMaxLinkTextBytes, ' ');
  CHECK(message_of([&] { encode_link(huge, "{}", kBase); }) ==
        "link: the text is longer than 1048576 bytes (got 1048594)");
  // letters that do not repeat: each costs 8 bits, so 60000 of them pass the payload limit
  const std::string noise = link_vectors::letters(60000, 11);
  CHECK_THAT(message_of([&] { encode_link(noise, "{}", kBase); }),
             StartsWith("link: the payload is longer than 65536 characters (got "));
}

TEST_CASE("a link is the base, '#scene=' and the base64url payload", "[link]") {
  const std::string link = encode_link("{}", "{}", "https://example.org/p?x=1");
  CHECK_THAT(link, StartsWith("https://example.org/p?x=1#scene="));
  const std::string payload = link.substr(link.find('=', link.find('#')) + 1);
  CHECK(payload.find_first_not_of(
            "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_") ==
        std::string::npos);
  CHECK(payload == base64url_encode(deflate_fixed(framed("{}", "{}"))));
}

TEST_CASE("normalized plan options name every key and read back to the same options",
          "[link][api]") {
  const auto keys_of = [](const std::string& text) {
    std::vector<std::string> keys;
    const auto doc = nlohmann::ordered_json::parse(text);
    for (const auto& item : doc.items()) keys.push_back(item.key());
    return keys;
  };
  const std::vector<std::string> all = {"planner",
                                        "grid",
                                        "time_limit_s",
                                        "seed",
                                        "allow_regrasps",
                                        "arbitration",
                                        "arbitration_epsilon",
                                        "bar_potential",
                                        "closeness_cells",
                                        "transit_step_deg",
                                        "bar_margin_m",
                                        "arm_clearance_m",
                                        "closeness_max_turn_deg",
                                        "regrasp_placement",
                                        "transit_retries",
                                        "transit_shortcuts",
                                        "cgrasp_cells_per_turn",
                                        "closeness_increments",
                                        "glue_increments",
                                        "max_jump_points",
                                        "jump_max_expansions",
                                        "successor_order",
                                        "walk_probability",
                                        "escape_attempts",
                                        "walk_max_steps",
                                        "max_minima",
                                        "transit_walk_max_steps",
                                        "transit_max_motions",
                                        "transit_goals_tried",
                                        "smoothing_trials",
                                        "potential_grid",
                                        "comfort_weight",
                                        "arm_potential_weight",
                                        "reach_votes_swap",
                                        "transit_fallback",
                                        "progress_interval_s"};
  const std::string defaults = api::normalized_plan_options("");
  CHECK(keys_of(defaults) == all);
  CHECK(api::normalized_plan_options("{}") == defaults);
  CHECK_THAT(defaults, StartsWith(R"({"planner":1,"grid":[128,128,120],"time_limit_s":60.0,)"));

  const auto same = [](const api::PlanOptions& a, const api::PlanOptions& b) {
    const Planner1Settings& p = a.planner1;
    const Planner1Settings& q = b.planner1;
    return a.planner == b.planner && a.time_limit_s == b.time_limit_s && a.seed == b.seed &&
           a.progress_interval_s == b.progress_interval_s && p.grid_x == q.grid_x &&
           p.grid_y == q.grid_y && p.grid_theta == q.grid_theta &&
           p.arbitration.rule == q.arbitration.rule &&
           p.arbitration.epsilon == q.arbitration.epsilon &&
           p.closeness_cells == q.closeness_cells && p.allow_regrasps == q.allow_regrasps &&
           p.transit.step_rad == q.transit.step_rad && p.bar_margin_m == q.bar_margin_m &&
           p.arm_clearance_m == q.arm_clearance_m &&
           p.closeness_max_turn_rad == q.closeness_max_turn_rad &&
           p.regrasp_placement == q.regrasp_placement && p.transit_retries == q.transit_retries &&
           p.transit.shortcuts == q.transit.shortcuts;
  };
  for (const std::string& doc :
       {std::string(""), std::string(R"({"grid": [64, 64, 60], "seed": 42, "time_limit_s": 5})"),
        std::string(R"({"transit_step_deg": 2.7, "closeness_max_turn_deg": 13.3,
                        "arbitration": "sum", "regrasp_placement": "run_ends",
                        "seed": 18446744073709551615, "allow_regrasps": false})")}) {
    INFO(doc);
    const std::string normalized = api::normalized_plan_options(doc);
    CHECK(keys_of(normalized) == all);
    CHECK(same(api::read_plan_options(normalized), api::read_plan_options(doc)));
  }
  CHECK_THAT(message_of([] { api::normalized_plan_options(R"({"gird": 1})"); }),
             StartsWith("options.gird: unknown key"));
  CHECK_THAT(message_of([] { api::normalized_plan_options("{"); }), StartsWith("options"));
}

#if DUALARM_LINK_DECODER

TEST_CASE("the decoder gives back the texts of every shared vector", "[link]") {
  for (const auto& v : vectors()) {
    INFO(v.at("name").get<std::string>());
    const LinkTexts texts = decode_link(v.at("link").get<std::string>());
    CHECK(texts.scene_text == vector_scene(v));
    CHECK(texts.settings_text == v.at("settings_text").get<std::string>());
  }
}

TEST_CASE("zlib inflates the encoder's output to the framed text", "[link]") {
  std::vector<std::string> texts = {"", "a", "aaaa", framed("{}", "{}")};
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    texts.push_back(small_alphabet_text(static_cast<std::size_t>(seed * 997), seed,
                                        static_cast<int>(seed % 5 + 1)));
  }
  texts.push_back(link_vectors::letters(70000, 3) + link_vectors::letters(70000, 3));
  for (const std::string& text : texts) {
    INFO(text.size() << " bytes");
    CHECK(inflate_all(deflate_fixed(text)) == text);
  }
}

TEST_CASE("the decoder opens zlib's stored, fixed and dynamic blocks", "[link]") {
  const std::string scene = test::read_repo_file("scenes/figure-3.json");
  const std::string text = framed(R"({"seed":3})", scene);
  for (const int level : {0, 1, 6, 9}) {
    INFO("level " << level);
    const LinkTexts texts = decode_link(link_of_deflated(zlib_deflate(text, level)));
    CHECK(texts.scene_text == scene);
    CHECK(texts.settings_text == R"({"seed":3})");
  }
}

TEST_CASE("the decoder takes a whole link or its fragment alone", "[link]") {
  const std::string link = encode_link("{}", R"({"seed":2})", "https://example.org/a/b?c=d");
  const std::string fragment = link.substr(link.find('#'));
  CHECK(decode_link(link).settings_text == R"({"seed":2})");
  CHECK(decode_link(fragment).settings_text == R"({"seed":2})");
}

TEST_CASE("the decoder names what is wrong with a broken link", "[link]") {
  const auto refused = [](const std::string& link) {
    return message_of([&] { decode_link(link); });
  };
  const std::string good = encode_link("{}", "{}", kBase);

  CHECK(refused("http://127.0.0.1:8080/") == "link: no '#scene=' fragment");
  CHECK(refused("http://127.0.0.1:8080/#plan=abc") == "link: no '#scene=' fragment");
  CHECK(refused("http://127.0.0.1:8080/#scene=") == "link: the payload is empty");
  CHECK(refused(std::string(kBase) + "#scene=" + std::string(70001, 'A')) ==
        "link: the payload is longer than 65536 characters (got 70001)");
  CHECK(refused(good.substr(0, 40) + "%" + good.substr(41)) ==
        "link: the payload is not base64url (character 12 is '%')");
  // valid base64url of bytes that are not DEFLATE (block type 11 is reserved)
  CHECK(refused(link_of_deflated("\xff\xff\xff")) == "link: the payload is not raw DEFLATE data");
  // a stream cut short, and one with bytes after its end
  const std::string deflated =
      deflate_fixed(framed("{}", test::read_repo_file("scenes/figure-2.json")));
  CHECK(refused(link_of_deflated(deflated.substr(0, deflated.size() - 5))) ==
        "link: the payload is not raw DEFLATE data");
  CHECK(refused(link_of_deflated(deflated + "junk")) ==
        "link: the payload is not raw DEFLATE data");
  // the texts inside
  CHECK(refused(link_of_deflated(deflate_fixed(framed("{}", "{\"name\": \"\xc3\x28\"}")))) ==
        "link: the text is not UTF-8");
  CHECK(refused(link_of_deflated(deflate_fixed("dualarm-link/2\n{}\n{}"))) ==
        "link: the text does not start with 'dualarm-link/1'");
  CHECK(refused(link_of_deflated(deflate_fixed("\xef\xbb\xbf"
                                               "dualarm-link/1\n{}\n{}"))) ==
        "link: the text does not start with 'dualarm-link/1'");
  CHECK(refused(link_of_deflated(deflate_fixed("dualarm-link/1{}\n{}"))) ==
        "link: the text does not start with 'dualarm-link/1'");
  CHECK(refused(link_of_deflated(deflate_fixed("dualarm-link/1\n{}"))) ==
        "link: the text has no line break after the settings");
  CHECK(refused(link_of_deflated(deflate_fixed(framed(std::string(4097, ' '), "{}")))) ==
        "link: the settings are longer than 4096 bytes (got 4097)");
  CHECK(decode_link(link_of_deflated(deflate_fixed(framed(std::string(4096, ' '), "{}"))))
            .settings_text.size() == 4096);
}

TEST_CASE("the decoder opens a text of exactly 1 MiB and refuses one byte more", "[link]") {
  const std::string head = framed("{}", "");
  const std::string at_limit = head + std::string(kMaxLinkTextBytes - head.size(), 'x');
  CHECK(decode_link(link_of_deflated(zlib_deflate(at_limit, 9))).scene_text.size() ==
        kMaxLinkTextBytes - head.size());
  CHECK(message_of([&] { decode_link(link_of_deflated(zlib_deflate(at_limit + "x", 9))); }) ==
        "link: the scene inflates to more than 1048576 bytes");
}

TEST_CASE("a deflate bomb is refused without inflating it", "[link]") {
  // 40 MB of zeros fit in a link (about 54000 characters); 100 MB do not
  const std::string zeros(40'000'000, '\0');
  const std::string bomb = link_of_deflated(zlib_deflate(framed("{}", zeros), 9));
  REQUIRE(bomb.size() - bomb.find('=') - 1 <= kMaxLinkPayloadChars);
  const auto started = std::chrono::steady_clock::now();
  CHECK(message_of([&] { decode_link(bomb); }) ==
        "link: the scene inflates to more than 1048576 bytes");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  INFO("refused in " << seconds << " s");
  CHECK(seconds < 5.0);  // a bound on work, not a benchmark: inflating it all takes no longer

  const std::string bigger = link_of_deflated(zlib_deflate(std::string(100'000'000, '\0'), 9));
  CHECK_THAT(message_of([&] { decode_link(bigger); }),
             StartsWith("link: the payload is longer than 65536 characters (got "));
}

TEST_CASE("a link's texts meet the scene and options readers, prefixed as by plan", "[link][api]") {
  const std::string scene = test::read_repo_file("tests/data/scenes/p1-free.json");
  const LinkTexts bad_scene = api::decode_link(api::encode_link("{\"format\": ", "{}", kBase));
  CHECK_THAT(
      message_of([&] { api::plan_result(bad_scene.scene_text, bad_scene.settings_text, {}, {}); }),
      StartsWith("scene: "));
  const LinkTexts bad_options =
      api::decode_link(api::encode_link(scene, R"({"grid":[32,32,4]})", kBase));
  CHECK(message_of([&] {
          api::plan_result(bad_options.scene_text, bad_options.settings_text, {}, {});
        }) == "options.grid[2]: must be from 8 to 720 (got 4)");
  const LinkTexts good = api::decode_link(api::encode_link(scene, R"({"grid":[32,32,40]})", kBase));
  CHECK(api::plan_result(good.scene_text, good.settings_text, {}, {}).status == PlanStatus::Solved);
}

#endif
