// output.hpp - output files for every subcommand, honouring what the path is.
//
// -o PATH is resolved first (symbolic links followed to their target):
//  - a regular file or a new name: written atomically, to a temporary
//    TARGET.tmp.PID.RANDOM beside the target (created exclusively, never
//    through a planted file or symlink: io/files.hpp create_temporary) and renamed over it, so a killed run
//    leaves either the old file or the complete new one (an existing file
//    keeps its permission bits; a symlink keeps pointing at the new file);
//  - a file descriptor (/dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N,
//    also through symlinks): written into that descriptor, as a shell does;
//  - anything else that exists (character device, FIFO, socket): opened and
//    written into, never replaced;
//  - a directory: an error.
// The temporary is created (or a stream's writability checked) before any
// computation: an unwritable path is an error up front, not after a long
// sweep. "" or "-" is stdout. Every write is checked: a full disk or
// /dev/full is an OutputError naming the path and errno, and leaves no
// temporary. SIGINT/SIGTERM remove the temporary too (interrupt.hpp).
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

#include "interrupt.hpp"
#include "vlmfig/io/files.hpp"

namespace vlmfig::cli {

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

namespace detail {

// N when `p` names an open descriptor the way /dev/stdout does, else -1.
inline int descriptor_alias(const std::filesystem::path& p) {
  const std::string s = p.string();
  if (s == "/dev/stdin") return 0;
  if (s == "/dev/stdout") return 1;
  if (s == "/dev/stderr") return 2;
  for (const std::string& prefix :
       {std::string("/dev/fd/"), std::string("/proc/self/fd/"), "/proc/" + std::to_string(::getpid()) + "/fd/"}) {
    if (s.rfind(prefix, 0) != 0) continue;
    const std::string n = s.substr(prefix.size());
    if (!n.empty() && n.size() < 9 && n.find_first_not_of("0123456789") == std::string::npos) return std::stoi(n);
  }
  return -1;
}

inline std::string errno_text(int e) { return std::strerror(e); }

inline bool write_all(int fd, const std::string& text) { return vlmfig::io::write_all(fd, text); }

}  // namespace detail

class Output {
 public:
  enum class Kind { descriptor, atomic, stream };

  explicit Output(std::string path) : path_(std::move(path)) {
    install_interrupt_cleanup();
    if (path_.empty() || path_ == "-") {
      kind_ = Kind::descriptor;
      fd_ = 1;
      return;
    }
    resolve();
    if (kind_ == Kind::descriptor) {
      const int fl = ::fcntl(fd_, F_GETFL);
      if (fl < 0 || (fl & O_ACCMODE) == O_RDONLY)
        throw OutputError("cannot write the output " + path_ + " (descriptor " + std::to_string(fd_) +
                          (fl < 0 ? " is not open)" : " is open read-only)"));
    } else if (kind_ == Kind::stream) {
      if (::access(target_.c_str(), W_OK) != 0)
        throw OutputError("cannot write the output " + path_ + " (" + detail::errno_text(errno) + ")");
    } else {
      open_temporary();
    }
  }
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;
  ~Output() { discard(); }

  void commit(const std::string& text) {
    if (kind_ == Kind::descriptor) {
      std::cout.flush();
      if (!detail::write_all(fd_, text)) fail_write(errno);
      return;
    }
    if (kind_ == Kind::stream) {
      const int fd = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC);
      if (fd < 0) fail_write(errno);
      const bool ok = detail::write_all(fd, text);
      const int e = errno;
      if (::close(fd) != 0 && ok) fail_write(errno);
      if (!ok) fail_write(e);
      return;
    }
    if (!detail::write_all(tmp_fd_, text) || ::fsync(tmp_fd_) != 0) fail_write(errno);
    const int fd = tmp_fd_;
    tmp_fd_ = -1;
    if (::close(fd) != 0) fail_write(errno);
    if (::rename(tmp_.c_str(), target_.c_str()) != 0) fail_write(errno);
    forget_temporary(tmp_slot_);
    tmp_slot_ = -1;
    tmp_.clear();
  }

  // OutputError when the output would replace or write into `input` (the
  // same file by device and inode, also through symbolic links or another
  // name): a run must never destroy what it reads.
  void refuse_input(const std::string& input) const {
    if (kind_ == Kind::descriptor || target_.empty()) return;
    struct stat in {}, outst {};
    if (::stat(input.c_str(), &in) != 0 || ::stat(target_.c_str(), &outst) != 0) return;  // a new name
    if (in.st_dev == outst.st_dev && in.st_ino == outst.st_ino)
      throw OutputError("-o " + path_ + " is the input file " + input +
                        " (the same file: device and inode); refusing to overwrite an input, give another output");
  }

  const std::string& path() const noexcept { return path_; }
  // A regular file (or a new name) written atomically: the only kind of
  // output beside which a sweep journal PATH.partial is kept.
  bool is_file() const noexcept { return kind_ == Kind::atomic; }
  Kind kind() const noexcept { return kind_; }
  // The file written: the path with its symlinks resolved (atomic, stream).
  const std::string& target() const noexcept { return target_; }

 private:
  void resolve() {
    namespace fs = std::filesystem;
    // Not normalised lexically: "dir/../x" through a symlinked dir is where
    // the kernel puts it (as for the journal PATH.partial beside it).
    fs::path p = fs::absolute(fs::path(path_));
    for (int hops = 0; hops < 40; ++hops) {
      if (const int fd = detail::descriptor_alias(p.lexically_normal()); fd >= 0) {
        kind_ = Kind::descriptor;
        fd_ = fd;
        return;
      }
      struct stat st {};
      if (::lstat(p.c_str(), &st) != 0) {
        if (errno != ENOENT)
          throw OutputError("cannot write the output " + path_ + " (" + detail::errno_text(errno) + ")");
        kind_ = Kind::atomic;  // a new name (or a dangling symlink's target)
        target_ = p.string();
        return;
      }
      if (S_ISLNK(st.st_mode)) {
        std::error_code ec;
        const fs::path to = fs::read_symlink(p, ec);
        if (ec) throw OutputError("cannot write the output " + path_ + " (" + ec.message() + ")");
        p = to.is_absolute() ? to : p.parent_path() / to;
        continue;
      }
      target_ = p.string();
      if (S_ISDIR(st.st_mode)) throw OutputError("cannot write the output " + path_ + " (it is a directory)");
      if (S_ISREG(st.st_mode)) {
        kind_ = Kind::atomic;
        mode_ = st.st_mode & 07777;
        keep_mode_ = true;
      } else {
        kind_ = Kind::stream;  // character device, FIFO, socket, block device
      }
      return;
    }
    throw OutputError("cannot write the output " + path_ + " (too many levels of symbolic links)");
  }

  void open_temporary() {
    // A new file (O_EXCL|O_NOFOLLOW, a random name): never a file or
    // symbolic link planted under a guessable name.
    try {
      vlmfig::io::TemporaryFile t = vlmfig::io::create_temporary(target_, ".tmp", 0666);
      tmp_fd_ = t.fd;
      tmp_ = t.path;
    } catch (const std::exception&) {
      const int e = errno;
      tmp_.clear();
      throw OutputError("cannot write the output file " + path_ + " (" + detail::errno_text(e) + ")");
    }
    if (keep_mode_) (void)::fchmod(tmp_fd_, mode_);
    tmp_slot_ = remember_temporary(tmp_);
  }

  void discard() noexcept {
    if (tmp_fd_ >= 0) ::close(tmp_fd_);
    tmp_fd_ = -1;
    if (!tmp_.empty()) ::unlink(tmp_.c_str());  // not committed: no partial output
    tmp_.clear();
    forget_temporary(tmp_slot_);
    tmp_slot_ = -1;
  }

  [[noreturn]] void fail_write(int e) {
    discard();
    throw OutputError("writing the output " + path_ + " failed (" + detail::errno_text(e) + ")");
  }

  std::string path_, target_, tmp_;
  Kind kind_ = Kind::atomic;
  int fd_ = -1, tmp_fd_ = -1, tmp_slot_ = -1;
  mode_t mode_ = 0;
  bool keep_mode_ = false;
};

}  // namespace vlmfig::cli
