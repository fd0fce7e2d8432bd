// io/files.cpp - see io/files.hpp.
#include "vlmfig/io/files.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace vlmfig::io {

void write_file_atomic(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write " + path.string() + " (" + std::strerror(errno) + ")");
    f << text;
    f.close();
    if (!f) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("writing " + path.string() + " failed");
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
  const std::filesystem::path probe = dir / (".vlmfig-write-test." + std::to_string(::getpid()));
  {
    std::ofstream f(probe, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("output directory " + dir.string() + " is not writable (" + std::strerror(errno) + ")");
  }
  std::filesystem::remove(probe, ec);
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
