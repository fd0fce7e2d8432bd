// io/namelist.hpp - translate a Case and one operating point into the
// namelist of the Fortran port (legacy_fortran/vlmnml.f: groups &PANEL and
// &DATA, angles in degrees, F77LIT off = double inputs).
#pragma once

#include <string>
#include <vector>

#include "vlmfig/case.hpp"

namespace vlmfig::io {

// What the 1990 program (the Fortran port, legacy_fortran/vlmnml.f) cannot
// take, beyond validate(): the legacy variant only (no quirk switch, no
// camber or twist, uniform spacing), BLOK.FOR's array limits NCHORD <= 10,
// NSPAN <= 9, NWAKE <= 19, at most 9 leading-edge and 10 trailing-edge flaps,
// and the hard-coded wake tolerance 0.01 deg. Each issue names key, value
// and the limit with its array. (alpha = 0 is a validate() issue of the
// legacy variant.)
std::vector<ValidationIssue> fortran_port_issues(const Case& c);

// Throws std::invalid_argument when the case cannot be expressed in the 1990
// program (array limits, non-uniform spacing, reference switches, ...).
std::string write_namelist(const Case& c, const OperatingPoint& op);

}  // namespace vlmfig::io
