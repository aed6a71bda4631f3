#include "compensim/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace compensim {
namespace {

constexpr mode_t kWriteBits = S_IWUSR | S_IWGRP | S_IWOTH;

std::string folder_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string name_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

[[noreturn]] void refuse_write(const std::string& path, const std::string& reason,
                               FileError::Reason why = FileError::Reason::Other) {
  throw FileError("cannot write " + path + ": " + reason, why);
}

FileError::Reason reason_of(int error) {
  switch (error) {
    case ENOENT:
    case ENOTDIR:
      return FileError::Reason::Missing;
    case EACCES:
    case EPERM:
    case EROFS:
      return FileError::Reason::Permission;
    case EISDIR:
      return FileError::Reason::Directory;
    default:
      return FileError::Reason::Other;
  }
}

[[noreturn]] void refuse_write_errno(const std::string& path, int error) {
  refuse_write(path, std::strerror(error), reason_of(error));
}

/// The permission bits a new file gets: 0666 less the umask, read without changing it
/// (/proc/self/status has it since Linux 4.7; otherwise the common 022).
mode_t new_file_mode() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("Umask:", 0) == 0)
      return 0666 & ~static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
  return 0644;
}

/// An existing regular file the user has made read-only is refused, also for root (who could
/// write it): write_file replaces content, and a write-protected file says not to.
void check_existing_regular(const std::string& path, const struct stat& st) {
  if ((st.st_mode & kWriteBits) == 0)
    refuse_write(path, std::string(std::strerror(EACCES)) + " (the file is read-only)",
                 FileError::Reason::Permission);
  if (faccessat(AT_FDCWD, path.c_str(), W_OK, AT_EACCESS) != 0) refuse_write_errno(path, errno);
}

enum class Target { Create, Replace, InPlace };

/// How `path` is written: a new file or a regular file through a temporary file and a rename,
/// anything else (a device, a FIFO, a symlink's target) in place. Throws for a folder, a
/// read-only file, or a path whose folder is missing.
Target plan_write(const std::string& path, struct stat& st) {
  if (path.empty()) refuse_write(path, "empty file name");
  if (lstat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) refuse_write_errno(path, errno);
    return Target::Create;
  }
  if (S_ISDIR(st.st_mode)) refuse_write_errno(path, EISDIR);
  if (S_ISREG(st.st_mode)) {
    check_existing_regular(path, st);
    return Target::Replace;
  }
  if (S_ISLNK(st.st_mode)) {
    struct stat target {};
    if (stat(path.c_str(), &target) == 0) {
      if (S_ISDIR(target.st_mode)) refuse_write_errno(path, EISDIR);
      if (S_ISREG(target.st_mode)) check_existing_regular(path, target);
    }
  }
  return Target::InPlace;
}

int make_temporary(const std::string& path, std::string& temporary) {
  std::string pattern = folder_of(path) + "/." + name_of(path) + ".tmp-XXXXXX";
  const int fd = mkostemp(pattern.data(), O_CLOEXEC);
  if (fd < 0) refuse_write_errno(path, errno);
  temporary = pattern;
  return fd;
}

void sync_folder(const std::string& path) {
  // Best effort: the rename is durable once the folder is synced; not every file system allows it.
  const int fd = open(folder_of(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  fsync(fd);
  close(fd);
}

}  // namespace

OutputFile::OutputFile(const std::string& path) : path_(path) {
  struct stat st {};
  const Target target = plan_write(path, st);
  if (target == Target::InPlace) {
    in_place_ = true;
    // O_TRUNC empties a symlink's regular target; devices and FIFOs ignore it.
    fd_ = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOCTTY, 0666);
    if (fd_ < 0) refuse_write_errno(path, errno);
    return;
  }
  fd_ = make_temporary(path, temporary_);
  const mode_t mode = target == Target::Replace ? (st.st_mode & 07777) : new_file_mode();
  if (fchmod(fd_, mode) != 0) fail(std::strerror(errno));
  // Keep the owner of a file replaced by another user (root); others cannot, and need not.
  if (target == Target::Replace && (st.st_uid != geteuid() || st.st_gid != getegid()))
    (void)!fchown(fd_, st.st_uid, st.st_gid);
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) close(fd_);
  if (!temporary_.empty()) unlink(temporary_.c_str());
}

void OutputFile::fail(const std::string& reason) {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  if (!temporary_.empty()) unlink(temporary_.c_str());
  temporary_.clear();
  refuse_write(path_, reason);
}

void OutputFile::write(std::string_view bytes) {
  if (fd_ < 0) refuse_write(path_, "the file is already closed");
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(std::strerror(errno));
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

void OutputFile::commit() {
  if (fd_ < 0) refuse_write(path_, "the file is already closed");
  struct stat st {};
  const bool regular = fstat(fd_, &st) == 0 && S_ISREG(st.st_mode);
  if (regular && fsync(fd_) != 0) fail(std::strerror(errno));
  const int fd = fd_;
  fd_ = -1;
  if (close(fd) != 0) {
    const int error = errno;
    fd_ = -1;
    fail(std::strerror(error));
  }
  if (in_place_) return;
  if (rename(temporary_.c_str(), path_.c_str()) != 0) fail(std::strerror(errno));
  temporary_.clear();
  sync_folder(path_);
}

void write_file(const std::string& path, std::string_view content) {
  OutputFile file(path);
  file.write(content);
  file.commit();
}

void check_writable(const std::string& path) {
  struct stat st {};
  const Target target = plan_write(path, st);
  if (target == Target::InPlace) {
    // A FIFO is not opened here: opening and closing it would give its reader an end of file.
    if (faccessat(AT_FDCWD, path.c_str(), W_OK, AT_EACCESS) == 0) return;
    const int error = errno;
    if (error != ENOENT) refuse_write_errno(path, error);
    // A symbolic link to nothing yet: the write creates its target, so the target's folder
    // must exist and be writable now, not after the study (docs/cli.md).
    std::error_code link_error;
    std::filesystem::path target = std::filesystem::read_symlink(path, link_error);
    if (link_error) return;
    if (target.is_relative()) target = std::filesystem::path(path).parent_path() / target;
    const std::string folder = target.has_parent_path() ? target.parent_path().string() : ".";
    if (faccessat(AT_FDCWD, folder.c_str(), W_OK, AT_EACCESS) != 0) refuse_write_errno(path, errno);
    return;
  }
  std::string temporary;
  close(make_temporary(path, temporary));
  unlink(temporary.c_str());
}

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
  const std::string quoted = quote_for_message(path, 200);
  const auto refuse = [&](const std::string& why, FileError::Reason reason) -> std::string {
    throw FileError(quoted + ": " + why, reason);
  };
  // O_NONBLOCK: opening a FIFO with no writer returns at once, and fstat then refuses it.
  const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    const int error = errno;
    if (error == ENOENT) return refuse("no such file", FileError::Reason::Missing);
    if (error == EACCES || error == EPERM) return refuse("permission denied", FileError::Reason::Permission);
    return refuse(std::string("cannot open: ") + std::strerror(error), reason_of(error));
  }
  struct Closer {
    int fd;
    ~Closer() { close(fd); }
  } closer{fd};
  struct stat st {};
  if (fstat(fd, &st) != 0) return refuse(std::strerror(errno), FileError::Reason::Other);
  if (S_ISDIR(st.st_mode)) return refuse("is a directory, not a file", FileError::Reason::Directory);
  if (!S_ISREG(st.st_mode))
    return refuse("not a regular file (a FIFO, a device or a socket); only regular files are read",
                  FileError::Reason::NotRegular);
  const std::string too_large = "larger than the limit of " + std::to_string(max_bytes) + " bytes";
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    return refuse(too_large + " (" + std::to_string(st.st_size) + " bytes)", FileError::Reason::TooLarge);
  std::string text;
  char buffer[65536];
  for (;;) {
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      return refuse(std::string("cannot read: ") + std::strerror(errno), FileError::Reason::Other);
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) return refuse(too_large, FileError::Reason::TooLarge);  // it grew
  }
  if (text.empty()) return refuse("the file is empty", FileError::Reason::Empty);
  return text;
}

namespace {

/// Length of the valid UTF-8 sequence at text[i], or 0 where the byte starts none.
std::size_t utf8_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t n = 0;
  unsigned char low = 0x80, high = 0xBF;  // the second byte's range (excludes overlongs, surrogates)
  if (lead >= 0xC2 && lead <= 0xDF)
    n = 2;
  else if (lead >= 0xE0 && lead <= 0xEF)
    n = 3, low = lead == 0xE0 ? 0xA0 : 0x80, high = lead == 0xED ? 0x9F : 0xBF;
  else if (lead >= 0xF0 && lead <= 0xF4)
    n = 4, low = lead == 0xF0 ? 0x90 : 0x80, high = lead == 0xF4 ? 0x8F : 0xBF;
  else
    return 0;
  if (i + n > text.size() || byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return n;
}

}  // namespace

namespace {

/// `text` with control characters and bytes that are not UTF-8 escaped (\n, \t, \r, \xNN), and,
/// when `quoting`, its quotes and backslashes too; at most `max_chars` characters of it.
/// `*whole` says whether all of it fitted.
std::string escaped(std::string_view text, std::size_t max_chars, bool quoting, bool* whole) {
  std::string out;
  std::size_t i = 0, chars = 0;
  for (; i < text.size() && chars < max_chars; ++chars) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x80) {
      if (const std::size_t n = utf8_length(text, i)) {
        out.append(text.substr(i, n));
        i += n;
        continue;
      }
    }
    ++i;
    if (quoting && (c == '"' || c == '\\')) {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c < 0x20 || c >= 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  *whole = i == text.size();
  return out;
}

std::string cut_note(std::string_view text) {
  return " (" + std::to_string(text.size()) + " bytes)";
}

}  // namespace

std::string printable_message(std::string_view text, std::size_t max_chars) {
  bool whole = true;
  std::string out = escaped(text, max_chars, false, &whole);
  return whole ? out : out + "…" + cut_note(text);
}

std::string quote_for_message(std::string_view text, std::size_t max_chars) {
  bool whole = true;
  const std::string out = escaped(text, max_chars, true, &whole);
  return "\"" + out + (whole ? "\"" : "…\"" + cut_note(text));
}

}  // namespace compensim
