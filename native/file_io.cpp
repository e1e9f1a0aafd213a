#include "file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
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

std::string cannot_write(const std::string& path, int error) {
  return "cannot write '" + path + "': " + reason(error);
}

// Writes all of `text` to `fd`; false with errno set when a write fails.
bool write_all(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t wrote = ::write(fd, text.data(), text.size());
    if (wrote < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    text.remove_prefix(static_cast<std::size_t>(wrote));
  }
  return true;
}

// The file a path names: a symbolic link's target, so that the link stays a link.
std::string resolved(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_symlink(path, error)) return path;
  const std::filesystem::path target = std::filesystem::canonical(path, error);
  return error ? path : target.string();
}

std::string folder_of(const std::string& path) {
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  return folder.empty() ? "." : folder.string();
}

// True when `path` is written in place: standard output, or an existing device or pipe, which a
// rename would replace rather than write to.
bool written_in_place(const std::string& path) {
  if (path == "-") return true;
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
}

// The temporary files of one write_outputs call; those not renamed are removed.
class Staged {
 public:
  Staged() = default;
  Staged(const Staged&) = delete;
  Staged& operator=(const Staged&) = delete;
  ~Staged() {
    for (const Entry& entry : entries_) ::unlink(entry.temp.c_str());
  }

  // Writes `text` to a new temporary file in the folder of `target`, with the mode (and, where
  // allowed, the owner) the target has, or a new file would get.
  void add(const std::string& path, const std::string& target, std::string_view text) {
    std::string temp = folder_of(target) + "/." +
                       std::filesystem::path(target).filename().string() + ".tmp-XXXXXX";
    const int fd = ::mkstemp(temp.data());
    if (fd < 0) throw WriteError(cannot_write(path, errno));
    entries_.push_back({path, target, temp});
    struct stat st {};
    if (::stat(target.c_str(), &st) == 0) {
      ::fchmod(fd, st.st_mode & 07777);
      // only a privileged user can give a file away; otherwise the writer owns the new file
      if (st.st_uid != ::geteuid() || st.st_gid != ::getegid()) {
        [[maybe_unused]] const int ignored = ::fchown(fd, st.st_uid, st.st_gid);
      }
    } else {
      const mode_t mask = ::umask(0);
      ::umask(mask);
      ::fchmod(fd, 0666 & ~mask);
    }
    const bool written = write_all(fd, text) && ::fsync(fd) == 0;
    const int error = errno;
    const bool closed = ::close(fd) == 0;
    if (!written || !closed) throw WriteError(cannot_write(path, written ? errno : error));
  }

  // Renames every temporary file over its target, then syncs the folders.
  void commit() {
    while (!entries_.empty()) {
      const Entry entry = entries_.front();
      if (std::rename(entry.temp.c_str(), entry.target.c_str()) != 0)
        throw WriteError(cannot_write(entry.path, errno));
      entries_.erase(entries_.begin());
      // the rename itself reaches the disk with its folder; a folder that cannot be synced
      // (some file systems refuse) still holds the new file
      const int folder = ::open(folder_of(entry.target).c_str(), O_RDONLY | O_DIRECTORY);
      if (folder >= 0) {
        ::fsync(folder);
        ::close(folder);
      }
    }
  }

 private:
  struct Entry {
    std::string path;    // as given, for messages
    std::string target;  // the file replaced
    std::string temp;
  };
  std::vector<Entry> entries_;
};

void write_in_place(const std::string& path, std::string_view text) {
  if (path == "-") {
    std::cout.write(text.data(), static_cast<std::streamsize>(text.size()));
    finish_stdout();
    return;
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) throw WriteError(cannot_write(path, errno));
  const bool written = write_all(fd, text);
  const int error = errno;
  const bool closed = ::close(fd) == 0;
  if (!written || !closed) throw WriteError(cannot_write(path, written ? errno : error));
}

}  // namespace

FileTooLong::FileTooLong(const std::string& path, std::optional<std::uint64_t> bytes)
    : FileError("cannot read '" + path + "': longer than the limit"), bytes_(bytes) {}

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
  if (text.size() > limit) {
    // the size of a regular file is known; a pipe's or a device's is not
    struct stat st {};
    const bool sized = ::fstat(::fileno(file.get()), &st) == 0 && S_ISREG(st.st_mode);
    throw FileTooLong(path,
                      sized ? std::optional<std::uint64_t>(static_cast<std::uint64_t>(st.st_size))
                            : std::nullopt);
  }
  return text;
}

void check_output(const std::string& path) {
  if (path == "-") return;
  if (path.empty()) throw FileError("cannot write '': the file name is empty");
  const std::string target = resolved(path);
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw FileError(cannot_write(path, EISDIR));
    if (::access(target.c_str(), W_OK) != 0) throw FileError(cannot_write(path, errno));
    if (!S_ISREG(st.st_mode)) return;
  } else if (errno != ENOENT) {
    throw FileError(cannot_write(path, errno));
  }
  // the temporary file goes beside the target
  const std::string folder = folder_of(target);
  if (::stat(folder.c_str(), &st) != 0) throw FileError(cannot_write(path, errno));
  if (!S_ISDIR(st.st_mode)) throw FileError(cannot_write(path, ENOTDIR));
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    throw FileError("cannot write '" + path + "': its folder '" + folder +
                    "' is not writable: " + reason(errno));
  }
}

void write_outputs(const std::vector<Output>& outputs) {
  for (const Output& output : outputs) check_output(output.path);
  Staged staged;
  for (const Output& output : outputs) {
    const std::string target = resolved(output.path);
    if (!written_in_place(target)) staged.add(output.path, target, output.text);
  }
  // the texts that cannot be staged go last, so that a failure among them leaves the files
  for (const Output& output : outputs) {
    const std::string target = resolved(output.path);
    if (written_in_place(target)) write_in_place(output.path == "-" ? "-" : target, output.text);
  }
  staged.commit();
}

void write_text_file(const std::string& path, std::string_view text) {
  write_outputs({{path, text}});
}

// A terminal sees each line as it is printed, as with stdio's line buffering; a file or a pipe
// gets the text in large writes.
StdoutBuffer::StdoutBuffer() : buffer_(::isatty(STDOUT_FILENO) ? 0 : 1 << 16) {
  setp(buffer_.data(), buffer_.data() + buffer_.size());
}

StdoutBuffer::~StdoutBuffer() {
  drain();
}

int StdoutBuffer::take_error() {
  if (taken_) return 0;
  taken_ = error_ != 0;
  return error_;
}

bool StdoutBuffer::emit(std::string_view text) {
  // after a failure the rest is dropped: the CLI is about to report it
  if (error_ != 0) return false;
  if (!write_all(STDOUT_FILENO, text)) {
    error_ = errno != 0 ? errno : EIO;
    return false;
  }
  return true;
}

bool StdoutBuffer::drain() {
  const std::string_view pending(pbase(), static_cast<std::size_t>(pptr() - pbase()));
  setp(buffer_.data(), buffer_.data() + buffer_.size());
  return emit(pending);
}

StdoutBuffer::int_type StdoutBuffer::overflow(int_type c) {
  if (!drain()) return traits_type::eof();
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  const char ch = traits_type::to_char_type(c);
  if (buffer_.empty()) return emit({&ch, 1}) ? c : traits_type::eof();
  *pptr() = ch;
  pbump(1);
  return c;
}

std::streamsize StdoutBuffer::xsputn(const char* text, std::streamsize count) {
  if (count <= 0) return 0;
  if (count <= epptr() - pptr()) {
    std::memcpy(pptr(), text, static_cast<std::size_t>(count));
    pbump(static_cast<int>(count));
    return count;
  }
  // a text longer than the room left goes out in one write, after what is buffered
  if (!drain() || !emit({text, static_cast<std::size_t>(count)})) return 0;
  return count;
}

int StdoutBuffer::sync() {
  return drain() ? 0 : -1;
}

void finish_stdout() {
  std::cout.flush();
  auto* buffer = dynamic_cast<StdoutBuffer*>(std::cout.rdbuf());
  const int error = buffer != nullptr ? buffer->take_error() : 0;
  if (error != 0) throw WriteError("cannot write to standard output: " + reason(error));
}

}  // namespace dualarm::cli
