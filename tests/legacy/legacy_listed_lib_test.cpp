// The library build of the listed program (legacy_fortran/vlmlib.f,
// vlmfig_legacy_listed_lib; RESTORATION.md section 8), which the in-process
// benchmark BM_ListedPort times, against the vlmfig-legacy-listed executable.
//
// The claim is "the same program": every file the executable writes (the
// result file, whose reals carry 17 significant digits and so identify each
// double exactly; the OUT report of unit 9; the progress prints of unit 6)
// must be byte-identical for the first call in the process and for a
// repeated call. No tolerance: a difference of one bit in any written value
// fails the test. The repeated call is the point: the program relies on
// load-time state (zero-filled blank COMMON, DATA-initialised flags) that the
// library must restore on every call (RESTORATION.md R-U4, R-U1).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../support/legacy_runner.hpp"
#include "vlmlib.h"

using vlmfig_test::LegacyRun;
using vlmfig_test::parse_key_values;
using vlmfig_test::run_legacy;
using vlmfig_test::scratch_dir;
using vlmfig_test::slurp;

namespace {

struct LibRun {
  int rc = -1;
  std::string out6, out9, result;
};

LibRun run_library(const std::filesystem::path& dir, const std::string& tag) {
  const std::string o6 = (dir / (tag + "_stdout.txt")).string();
  const std::string o9 = (dir / (tag + "_fort.9")).string();
  const std::string res = (dir / (tag + "_result.txt")).string();
  LibRun r;
  r.rc = vlmfig_legacy_listed_run(o6.c_str(), o9.c_str(), res.c_str());
  r.out6 = slurp(o6);
  r.out9 = slurp(o9);
  r.result = slurp(res);
  return r;
}

}  // namespace

TEST(LegacyListedLibrary, FirstAndRepeatedCallsWriteWhatTheExecutableWritesBitForBit) {
  const LegacyRun exe = run_legacy(VLMFIG_LEGACY_LISTED, "", "listed_exe");
  ASSERT_EQ(exe.exit_code, 0) << exe.stderr_text;
  const std::string exe_stdout = slurp(exe.dir / "stdout.txt");
  ASSERT_FALSE(exe.result_bytes.empty());
  ASSERT_FALSE(exe.out_report.empty());
  ASSERT_FALSE(exe_stdout.empty());
  ASSERT_TRUE(exe.has("CL") && exe.has("CM"));

  const auto dir = scratch_dir("listed_lib");
  for (const char* call : {"first", "second", "third"}) {
    const LibRun lib = run_library(dir, call);
    ASSERT_EQ(lib.rc, 0) << call;
    // CL and CM named first for a readable failure; the whole file after.
    const auto kv = parse_key_values(lib.result);
    ASSERT_TRUE(kv.count("CL") && kv.count("CM")) << call;
    EXPECT_EQ(kv.at("CL"), exe.str("CL")) << call << " call";
    EXPECT_EQ(kv.at("CM"), exe.str("CM")) << call << " call";
    EXPECT_EQ(lib.result, exe.result_bytes) << call << " call: result file";
    EXPECT_EQ(lib.out9, exe.out_report) << call << " call: unit 9 (fort.9)";
    EXPECT_EQ(lib.out6, exe_stdout) << call << " call: unit 6 (stdout)";
  }
}

// The library's own input check: a path it cannot hold or the same file for
// two outputs is refused before anything is computed.
TEST(LegacyListedLibrary, RefusesPathsItCannotUse) {
  const auto dir = scratch_dir("listed_lib_bad");
  const std::string o6 = (dir / "stdout.txt").string(), o9 = (dir / "fort.9").string(),
                    res = (dir / "result.txt").string();
  const std::string too_long = (dir / std::string(600, 'x')).string();
  EXPECT_EQ(vlmfig_legacy_listed_run("", o9.c_str(), res.c_str()), 2);
  EXPECT_EQ(vlmfig_legacy_listed_run(o6.c_str(), too_long.c_str(), res.c_str()), 2);
  EXPECT_EQ(vlmfig_legacy_listed_run(o6.c_str(), o9.c_str(), too_long.c_str()), 2);
  EXPECT_EQ(vlmfig_legacy_listed_run(o6.c_str(), res.c_str(), res.c_str()), 2);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  // One file under two names (gfortran would end the process when VLMRES
  // opened it a second time): refused after units 6 and 9 are opened.
  const std::string alias = (dir / "." / "fort.9").string();
  EXPECT_EQ(vlmfig_legacy_listed_run(o6.c_str(), o9.c_str(), alias.c_str()), 2);
  EXPECT_TRUE(slurp(o9).empty());
  // Still usable after a refusal.
  EXPECT_EQ(vlmfig_legacy_listed_run(o6.c_str(), o9.c_str(), res.c_str()), 0);
  EXPECT_FALSE(slurp(res).empty());
}
