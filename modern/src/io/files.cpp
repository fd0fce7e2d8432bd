// io/files.cpp - see io/files.hpp.
#include "vlmfig/io/files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <random>
#include <stdexcept>

namespace vlmfig::io {

namespace {
constexpr std::size_t kNameMax = 255;  // NAME_MAX of Linux file systems

std::string random_suffix() {
  static std::atomic<unsigned long long> counter{0};
  static const unsigned long long seed = [] {
    std::random_device rd;
    return (static_cast<unsigned long long>(rd()) << 32) ^ rd();
  }();
  unsigned long long x = seed ^ (0x9E3779B97F4A7C15ULL * (counter.fetch_add(1) + 1));
  x ^= x >> 31;
  x *= 0xBF58476D1CE4E5B9ULL;
  x ^= x >> 29;
  static const char kAlphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::string s(8, 'a');
  for (char& ch : s) {
    ch = kAlphabet[x % 62];
    x /= 62;
  }
  return s;
}
}  // namespace

bool write_all(int fd, std::string_view text) {
  std::size_t off = 0;
  while (off < text.size()) {
    const ssize_t n = ::write(fd, text.data() + off, text.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    off += static_cast<std::size_t>(n);
  }
  return true;
}

std::string temporary_prefix(const std::string& target, std::string_view tag) {
  const std::filesystem::path t(target);
  std::string name = t.filename().string();
  // tag + "." + pid (at most 10 digits) + "." + 8 random characters
  const std::size_t room = kNameMax - (tag.size() + 20);
  if (name.size() > room) name.resize(room);
  name += tag;
  name += ".";
  return (t.has_parent_path() ? t.parent_path() / name : std::filesystem::path(name)).string();
}

TemporaryFile create_temporary(const std::string& target, std::string_view tag, mode_t mode) {
  const std::string prefix = temporary_prefix(target, tag) + std::to_string(::getpid()) + ".";
  for (int attempt = 0; attempt < 100; ++attempt) {
    TemporaryFile t;
    t.path = prefix + random_suffix();
    t.fd = ::open(t.path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode);
    if (t.fd >= 0) return t;
    if (errno != EEXIST && errno != ELOOP) break;
  }
  throw std::runtime_error("cannot create a temporary file beside " + target + " (" + std::strerror(errno) + ")");
}

void write_file_atomic(const std::filesystem::path& path, const std::string& text) {
  TemporaryFile t = create_temporary(path.string(), ".tmp", 0666);
  const std::filesystem::path tmp = t.path;
  {
    const bool ok = write_all(t.fd, text);
    const int e = errno;
    if (::close(t.fd) != 0 || !ok) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("writing " + path.string() + " failed (" + std::strerror(ok ? errno : e) + ")");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ec2;
    std::filesystem::remove(tmp, ec2);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + " (" + ec.message() + ")");
  }
}

void require_writable_directory(const std::filesystem::path& dir) {
  if (dir.empty()) throw std::runtime_error("output directory is empty");
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
    throw std::runtime_error("output directory " + dir.string() + " exists and is not a directory");
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create output directory " + dir.string() + " (" + ec.message() + ")");
  TemporaryFile probe;
  try {
    probe = create_temporary((dir / ".vlmfig-write-test").string(), "", 0600);
  } catch (const std::exception&) {
    throw std::runtime_error("output directory " + dir.string() + " is not writable (" + std::strerror(errno) + ")");
  }
  ::close(probe.fd);
  ::unlink(probe.path.c_str());
}

std::string xml_escape(std::string_view in) {
  std::string o;
  o.reserve(in.size());
  for (char c : in) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') o += ' ';  // not allowed in XML 1.0
        else o += c;
    }
  }
  return o;
}

}  // namespace vlmfig::io
