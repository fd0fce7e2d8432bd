// io/toml_reader.hpp - the TOML case reader (keys: docs/case-format.md).
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "vlmfig/case.hpp"

namespace vlmfig::io {

// Parse or validation error; key() names the offending TOML key.
class CaseError : public std::runtime_error {
 public:
  CaseError(std::string key, const std::string& message)
      : std::runtime_error(key.empty() ? message : key + ": " + message), key_(std::move(key)) {}
  // "key = value: rule" (describe()).
  explicit CaseError(const ValidationIssue& issue) : std::runtime_error(describe(issue)), key_(issue.key) {}
  const std::string& key() const noexcept { return key_; }

 private:
  std::string key_;
};

// Parses and validates (validate()); throws CaseError on the first problem.
// `variant` (the CLI's --variant) replaces the case's [model] variant: the
// model starts from that preset and the case's own [model] switches
// (leading_edge and every key of model_switches()) are applied on top, so
// an explicit switch is never dropped; the case's variant key is ignored.
// `method`, if given, replaces [model] method (the CLI's --method).
Case parse_case(std::string_view toml_text, std::string_view source_name = "<string>",
                std::optional<Variant> variant = std::nullopt, std::optional<Method> method = std::nullopt);
// Reads the file once (a pipe, FIFO or /dev/stdin gives its bytes only
// once), at most 1 MiB: `bytes`, if given, receives exactly the bytes parsed
// (the case fingerprint is computed from them).
Case read_case_file(const std::filesystem::path& path, std::string* bytes = nullptr,
                    std::optional<Variant> variant = std::nullopt, std::optional<Method> method = std::nullopt);
// The bytes of a case file, read once and at most 1 MiB (CaseError beyond).
std::string read_case_bytes(const std::filesystem::path& path);

// validate() again, throwing CaseError ("key = value: rule") on the first
// issue: for callers that change a case after reading it (e.g. the CLI's
// --variant, which can make alpha = 0 invalid).
void check_case(const Case& c);

}  // namespace vlmfig::io
