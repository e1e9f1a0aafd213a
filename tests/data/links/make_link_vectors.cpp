// Writes the links of tests/data/links/vectors.json with the C++ encoder: every vector's "link"
// is set to encode_link(scene, settings_text, base); the rest of the file is kept as it is.
//
// Usage: make_link_vectors <repo root>   (run after changing a vector or the encoder)

#include "dualarm/link.h"
#include "link_vectors.h"

#include <nlohmann/json.hpp>

#include <exception>
#include <fstream>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_link_vectors <repo root>\n";
    return 2;
  }
  const std::string root = argv[1];
  const std::string path = root + "/tests/data/links/vectors.json";
  try {
    auto doc = nlohmann::ordered_json::parse(dualarm::link_vectors::read_file(path));
    for (auto& vector : doc.at("vectors")) {
      const std::string scene = dualarm::link_vectors::scene_text(vector, root);
      vector["link"] = dualarm::encode_link(scene, vector.at("settings_text").get<std::string>(),
                                            vector.at("base").get<std::string>());
    }
    std::ofstream out(path, std::ios::binary);
    out << doc.dump(2) << '\n';
    if (!out) throw std::runtime_error("cannot write " + path);
    std::cout << "wrote " << doc.at("vectors").size() << " vectors to " << path << '\n';
  } catch (const std::exception& error) {
    std::cerr << error.what() << '\n';
    return 1;
  }
  return 0;
}
