// stale.hpp - the message of a "generated file is stale" test: the first
// lines that differ between the committed file and what the build generates
// now, and the one command that regenerates it (issue 24). Used by the
// variants-table, accuracy-report and robustness-report tests; the tutorial
// (run_tutorial.sh) and golden tests print their own diffs.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace vlmfig_test {

inline std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// "path is stale: lines A-B of the committed file differ from lines C-D of
// what this build generates" (the common first and last lines trimmed, as a
// diff's hunk), then up to `max_lines` of the committed lines ("-") and of
// the generated ones ("+") from the first difference (long lines cut at 300
// characters), then "regenerate: COMMAND".
inline std::string stale_message(const std::string& path, const std::string& committed,
                                 const std::string& generated, const std::string& command, int max_lines = 8) {
  const auto a = split_lines(committed), b = split_lines(generated);
  std::size_t head = 0;
  while (head < a.size() && head < b.size() && a[head] == b[head]) ++head;
  std::size_t tail = 0;
  while (tail < a.size() - head && tail < b.size() - head && a[a.size() - 1 - tail] == b[b.size() - 1 - tail]) ++tail;
  const std::size_t a_end = a.size() - tail, b_end = b.size() - tail;  // [head, end) differ
  auto cut = [](const std::string& s) { return s.size() > 300 ? s.substr(0, 300) + " ..." : s; };
  auto range = [](std::size_t from, std::size_t to) {
    return from >= to ? std::string("no lines (after line ") + std::to_string(from) + ")"
                      : "lines " + std::to_string(from + 1) + "-" + std::to_string(to);
  };
  std::ostringstream o;
  o << path << " is stale: " << range(head, a_end) << " of the committed file (" << a.size() << " lines) differ from "
    << range(head, b_end) << " of what this build generates (" << b.size() << " lines)";
  if (committed.empty()) o << "; the committed file is missing or empty";
  o << "; the first of them:\n";
  for (std::size_t i = head; i < a_end && i < head + static_cast<std::size_t>(max_lines); ++i)
    o << "  -" << cut(a[i]) << "\n";
  if (a_end - head > static_cast<std::size_t>(max_lines)) o << "  - ... " << a_end - head - max_lines << " more\n";
  for (std::size_t i = head; i < b_end && i < head + static_cast<std::size_t>(max_lines); ++i)
    o << "  +" << cut(b[i]) << "\n";
  if (b_end - head > static_cast<std::size_t>(max_lines)) o << "  + ... " << b_end - head - max_lines << " more\n";
  o << "regenerate: " << command << "\n(every generated file: cmake --build build --target regenerate)\n";
  return o.str();
}

}  // namespace vlmfig_test
