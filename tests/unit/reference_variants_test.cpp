// docs/variants.md embeds the generated effect table; it must be current.
#include <fstream>
#include <sstream>
#include <string>

#include "test_util.hpp"
#include "vlmfig/variants.hpp"
#include "../support/stale.hpp"

using namespace vlmfig;

TEST(ReferenceVariants, DocumentedEffectTableIsTheGeneratedOne) {
  std::ifstream in(VLMFIG_EXAMPLES_DIR "/../docs/variants.md");
  ASSERT_TRUE(in) << "docs/variants.md missing";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const auto b = doc.find(kVariantTableBegin);
  const auto e = doc.find(kVariantTableEnd);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  const auto start = b + kVariantTableBegin.size() + 1;  // after the marker's newline
  ASSERT_LT(start, e);
  const std::string embedded = doc.substr(start, e - start);
  const std::string generated = variant_effect_table();
  EXPECT_TRUE(embedded == generated) << vlmfig_test::stale_message(
      "docs/variants.md (the effect table)", embedded, generated,
      "build/bin/vlmfig variants --update docs/variants.md");
}
