// output.hpp - atomic output files for every subcommand.
//
// An output file is written to a temporary file beside it and renamed over
// it, so a killed run leaves either the old file or the complete new one. The
// temporary is opened before any computation: an unwritable path is an error
// up front, not after a long sweep. "" or "-" is stdout.
#pragma once

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

namespace vlmfig::cli {

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Output {
 public:
  explicit Output(std::string path) : path_(std::move(path)) {
    if (to_stdout()) return;
    tmp_ = path_ + ".tmp." + std::to_string(::getpid());
    file_.open(tmp_, std::ios::binary | std::ios::trunc);
    if (!file_) throw OutputError("cannot write the output file " + path_ + " (" + std::strerror(errno) + ")");
  }
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;
  ~Output() {
    if (!tmp_.empty()) {
      file_.close();
      std::error_code ec;
      std::filesystem::remove(tmp_, ec);  // not committed: no partial output
    }
  }
  void commit(const std::string& text) {
    if (to_stdout()) {
      std::cout << text;
      return;
    }
    file_ << text;
    file_.close();
    if (!file_) throw std::runtime_error("writing " + tmp_ + " failed");
    std::filesystem::rename(tmp_, path_);
    tmp_.clear();
  }
  const std::string& path() const noexcept { return path_; }

 private:
  bool to_stdout() const { return path_.empty() || path_ == "-"; }
  std::string path_, tmp_;
  std::ofstream file_;
};

}  // namespace vlmfig::cli
