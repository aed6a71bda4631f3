// Reading and writing files, in one place for the CLI, the report and the GUI (docs/cli.md,
// "Output files"). Std C++ and POSIX only: the core stays free of Qt.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace compensim {

/// A file could not be read or written. what() names the path and the reason (strerror or a
/// sentence), e.g. "cannot write out.json: No space left on device".
class FileError : public std::runtime_error {
 public:
  /// Why, for callers that answer some reasons differently (a missing scenario file may be a
  /// mistyped preset name).
  enum class Reason { Missing, Empty, Directory, Permission, TooLarge, NotRegular, Other };
  FileError(const std::string& message, Reason reason) : std::runtime_error(message), reason_(reason) {}
  Reason reason() const { return reason_; }

 private:
  Reason reason_;
};

/// A file opened for writing. A regular file (or a path that does not exist yet) is written to a
/// unique temporary file in the same folder and renamed over the path by commit(), so a reader
/// sees the old content or the new, never half of it; the original's mode (and, where allowed,
/// owner) is kept. A device, a FIFO or a symlink's target is written in place: /dev/null stays a
/// device and a symlink stays a symlink. Every write, sync and close is checked; each failure
/// throws FileError. Destroyed without commit(), a temporary file is removed.
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(std::string_view bytes);
  /// Flushes, syncs, closes and (for a regular file) renames into place.
  void commit();
  const std::string& path() const { return path_; }

 private:
  void fail(const std::string& reason);
  std::string path_, temporary_;  ///< temporary_ empty when written in place
  int fd_ = -1;
  bool in_place_ = false;
};

/// Writes `content` to `path` through an OutputFile.
void write_file(const std::string& path, std::string_view content);

/// Checks, before long work starts, that write_file(path, …) can succeed as far as can be known:
/// the folder exists and takes a temporary file (created and removed again), and an existing
/// file is writable. Neither creates nor truncates `path`, and never opens a FIFO (which would
/// hand its reader an end of file). Throws FileError with the same message write_file would give.
void check_writable(const std::string& path);

/// The content of the regular file at `path`, at most `max_bytes` long. Never blocks: FIFOs and
/// devices are refused, as are directories. Distinct messages (FileError) for a missing file, an
/// empty file, a directory, a permission error, a non-regular file and a file over the limit.
std::string read_text_file(const std::string& path, std::size_t max_bytes);

/// `text` for an error message: in double quotes, with quotes, backslashes, control characters
/// and bytes outside printable ASCII escaped (\n, \t, \xNN), cut after `max_chars` characters of
/// the original with "…" and the full length, so a message never echoes megabytes or raw bytes.
std::string quote_for_message(std::string_view text, std::size_t max_chars = 60);

/// A whole message made safe for a terminal (docs/cli.md): control characters (a newline too)
/// and bytes that are not UTF-8 escaped as \n, \t, \xNN, so that it stays one line and cannot
/// drive the terminal; cut after `max_chars` characters with "…" and its full length.
std::string printable_message(std::string_view text, std::size_t max_chars = 1000);

}  // namespace compensim
