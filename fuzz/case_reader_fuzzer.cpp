// libFuzzer target over the case reader and validation (issue 7): any byte
// string must give either a valid Case or a CaseError naming a key — never a
// crash, a hang, an uncaught exception of another type, or UB.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "vlmfig/io/toml_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const vlmfig::Case c = vlmfig::io::parse_case(text, "fuzz");
    (void)vlmfig::operating_points(c);
  } catch (const vlmfig::io::CaseError&) {
    // the expected outcome for bad input
  }
  return 0;
}
