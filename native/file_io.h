#pragma once
// Files for the CLI: read with the reader's size cap, write whole or not at all, fail with one
// clear sentence.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <string_view>
#include <vector>

namespace dualarm::cli {

// A file that cannot be read, or an output that cannot be used, found before anything is
// written; what() is the line the CLI prints.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A file longer than the reader's limit. bytes() is its size, unknown for a pipe or a device.
class FileTooLong : public FileError {
 public:
  FileTooLong(const std::string& path, std::optional<std::uint64_t> bytes);
  std::optional<std::uint64_t> bytes() const { return bytes_; }

 private:
  std::optional<std::uint64_t> bytes_;
};

// A write that failed after the work was done (a full disk, a file size limit, a closed standard
// output); what() is the line the CLI prints.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads at most `limit + 1` bytes, so that a longer file is never held whole; throws FileTooLong
// for it.
std::string read_text_file(const std::string& path, std::size_t limit);

// Throws FileError unless `path` can be written: "-" (standard output), a device or a pipe that
// is writable, or a file that is not a folder, in a folder that exists and is writable.
void check_output(const std::string& path);

struct Output {
  std::string path;  // "-" for standard output
  std::string_view text;
};

// Writes every output, or leaves every file as it was: each file goes to a temporary file beside
// it, synced to disk, and all are renamed into place once every text is written. A device, a pipe
// and standard output are written in place, before the renames. Throws FileError when an output
// cannot be used (see check_output) and WriteError when a write fails; a symbolic link is
// followed and its target replaced; a replaced file keeps its mode.
void write_outputs(const std::vector<Output>& outputs);

// write_outputs with one output.
void write_text_file(const std::string& path, std::string_view text);

// Standard output that remembers why a write failed, so that the CLI can end with the system's
// reason ("No space left on device") and a non-zero exit. Installed as std::cout's buffer.
class StdoutBuffer : public std::streambuf {
 public:
  StdoutBuffer();
  StdoutBuffer(const StdoutBuffer&) = delete;
  StdoutBuffer& operator=(const StdoutBuffer&) = delete;
  ~StdoutBuffer() override;

  // The errno of the first failed write, given once: 0 when none failed or it was taken.
  int take_error();

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* text, std::streamsize count) override;
  int sync() override;

 private:
  bool emit(std::string_view text);  // writes, or records why not
  bool drain();
  std::vector<char> buffer_;
  int error_ = 0;
  bool taken_ = false;
};

// Flushes std::cout; throws WriteError ("cannot write to standard output: <reason>") when a
// write to it failed, once: later calls do not throw for the same failure.
void finish_stdout();

}  // namespace dualarm::cli
