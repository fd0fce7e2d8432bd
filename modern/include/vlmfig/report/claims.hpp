// report/claims.hpp - the paper's claims (validation_data/paper_claims)
// checked against the Fortran port, the legacy variant and, when it is
// available, the reference variant.
//
// Every claim gets a verdict. "reproduced" / "not reproduced" are decided on
// the port and the legacy variant (both must pass; they agree to 1e-9 on
// every computed number, which the validation test asserts). A claim the
// port does not reproduce is reported with the best explanation at hand,
// never dropped. The wing of most chapter-3 figures and every lattice are
// not stated in the report: the checks presume the DATA.FOR 70 deg delta
// (dihedral -0.1 deg) on the PANEL.FOR 5 x 4 lattice, 10 wake nodes x 0.2 c0.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "vlmfig/report/dataset.hpp"
#include "vlmfig/report/sim.hpp"

namespace vlmfig::report {

// by_construction: the check recomputes an identity the code builds in (e.g.
// C2-14: Kp and Kv are defined from CL_p and CL_v in loads.cpp), so it holds
// whatever the physics and is no evidence; the computed deviation is shown.
enum class Verdict { reproduced, not_reproduced, not_checkable, not_checked, by_construction };
std::string verdict_name(Verdict v);

struct ClaimEngineValue {
  bool computed = false;
  std::string text;          // the port's / variant's value, readable
  std::vector<double> nums;  // the numbers behind it (agreement test)
  bool pass = false;
};

struct ClaimResult {
  std::string id, kind, page, figure, quantity, paper_value, checkable;
  std::array<ClaimEngineValue, 3> engines;  // port, legacy, reference
  Verdict verdict = Verdict::not_checked;
  std::string explanation;
};

// `claims` is the paper_claims data set; `datasets` all data sets (C3-01
// uses the Polhamus experiment).
std::vector<ClaimResult> check_claims(const DataSet& claims, const std::vector<DataSet>& datasets, Runner& runner);

}  // namespace vlmfig::report
