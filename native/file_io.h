#pragma once
// Files for the CLI: read with the reader's size cap, write whole, fail with one clear sentence.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dualarm::cli {

// A file that cannot be read or written; what() is the line the CLI prints.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads at most `limit + 1` bytes, so that a longer file is still refused by the document reader
// with its own size message, without ever holding more than that in memory.
std::string read_text_file(const std::string& path, std::size_t limit);

// Writes `text` to `path`, or to standard output when `path` is "-".
void write_text_file(const std::string& path, std::string_view text);

}  // namespace dualarm::cli
