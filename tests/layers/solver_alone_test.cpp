// solver_alone_test.cpp - the solver library on its own (tests/layers).
//
// This program links the solver library vlmfig and nothing of the tools
// (io, plot, report), with every object of the archive forced in: that it
// links at all is the main check (a solver source calling a tool function
// leaves an undefined symbol). The test then does what a find_package user
// does with it: read a case file, solve every sweep point, write the
// result, and read it back.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <string>

#include "vlmfig/analysis.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/io/writers.hpp"

TEST(SolverAlone, ReadsSolvesAndWritesACase) {
  const vlmfig::Case c = vlmfig::io::read_case_file(VLMFIG_EXAMPLES_DIR "/free_air_sweep.toml");
  const vlmfig::Result r = vlmfig::analyze(c);
  // One result per sweep point, in sweep order.
  const auto ops = vlmfig::operating_points(c);
  ASSERT_EQ(r.points.size(), ops.size());
  ASSERT_GE(r.points.size(), 2u);
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    EXPECT_EQ(r.points[i].index, i);
    EXPECT_TRUE(std::isfinite(r.points[i].loads.CL));
    ASSERT_TRUE(r.points[i].derivatives.has_value());  // the case asks for dCL/dalpha
    EXPECT_GT(r.points[i].derivatives->dCL_dalpha_per_deg, 0.0);
  }
  // Positive lift-curve slope: CL grows along the alpha sweep (5..30 deg;
  // the vortex lift only adds to it).
  for (std::size_t i = 1; i < r.points.size(); ++i) EXPECT_GT(r.points[i].loads.CL, r.points[i - 1].loads.CL) << i;
  // The result writer and its exact inverse.
  const nlohmann::json j = vlmfig::io::to_json(r);
  EXPECT_EQ(j.at("schema"), vlmfig::io::kResultSchema);
  EXPECT_EQ(vlmfig::io::to_json(vlmfig::io::result_from_json(j)), j);
}

TEST(SolverAlone, BadCaseNamesTheKey) {
  try {
    (void)vlmfig::io::parse_case("[lattice]\nchordwise = 0\n", "bad.toml");
    FAIL() << "a case with chordwise = 0 was accepted";
  } catch (const vlmfig::io::CaseError& e) {
    EXPECT_EQ(e.key(), "lattice.chordwise") << e.what();
  }
}
