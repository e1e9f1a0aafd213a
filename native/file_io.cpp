#include "file_io.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace dualarm::cli {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

std::string reason(int error) {
  return error != 0 ? std::strerror(error) : "unknown error";
}

}  // namespace

std::string read_text_file(const std::string& path, std::size_t limit) {
  errno = 0;
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) throw FileError("cannot read '" + path + "': " + reason(errno));
  std::string text;
  char buffer[1 << 16];
  while (text.size() <= limit) {
    const std::size_t want = std::min(sizeof buffer, limit + 1 - text.size());
    errno = 0;
    const std::size_t got = std::fread(buffer, 1, want, file.get());
    text.append(buffer, got);
    if (got < want) {
      // a directory opens but does not read (EISDIR)
      if (std::ferror(file.get())) throw FileError("cannot read '" + path + "': " + reason(errno));
      break;
    }
  }
  return text;
}

void write_text_file(const std::string& path, std::string_view text) {
  if (path == "-") {
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() ||
        std::fflush(stdout) != 0) {
      throw FileError("cannot write to standard output: " + reason(errno));
    }
    return;
  }
  errno = 0;
  File file(std::fopen(path.c_str(), "wb"));
  if (!file) throw FileError("cannot write '" + path + "': " + reason(errno));
  errno = 0;
  const bool written = std::fwrite(text.data(), 1, text.size(), file.get()) == text.size();
  // closing flushes; a full disk shows up here
  const bool closed = std::fclose(file.release()) == 0;
  if (!written || !closed) throw FileError("cannot write '" + path + "': " + reason(errno));
}

}  // namespace dualarm::cli
