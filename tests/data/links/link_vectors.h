#pragma once
// The texts of tests/data/links/vectors.json, shared by its generator (make_link_vectors) and the
// unit tests; tests/node/link.test.mjs builds them the same way.
//
// A vector's scene is one of "scene_file" (a path from the repo root), "scene_text", or
// "scene_pieces": a list of {"text": s, "times": n} (s repeated n times) and {"letters": n,
// "seed": s} (n letters a..z from xorshift32 seeded with s: text that does not repeat nearby, so
// that the encoder's matches reach far back).

#include <nlohmann/json.hpp>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace dualarm::link_vectors {

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string letters(std::size_t count, std::uint32_t seed) {
  std::string out;
  out.reserve(count);
  std::uint32_t x = seed;
  for (std::size_t k = 0; k < count; ++k) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    out += static_cast<char>('a' + x % 26);
  }
  return out;
}

inline std::string scene_text(const nlohmann::ordered_json& vector, const std::string& root) {
  if (vector.contains("scene_file")) {
    return read_file(root + "/" + vector.at("scene_file").get<std::string>());
  }
  if (vector.contains("scene_text")) return vector.at("scene_text").get<std::string>();
  std::string text;
  for (const auto& piece : vector.at("scene_pieces")) {
    if (piece.contains("letters")) {
      text +=
          letters(piece.at("letters").get<std::size_t>(), piece.at("seed").get<std::uint32_t>());
    } else {
      const std::string unit = piece.at("text").get<std::string>();
      for (std::size_t k = 0, n = piece.at("times").get<std::size_t>(); k < n; ++k) text += unit;
    }
  }
  return text;
}

}  // namespace dualarm::link_vectors
