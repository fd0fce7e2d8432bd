// io/namelist.hpp - translate a Case and one operating point into the
// namelist of the Fortran port (legacy_fortran/vlmnml.f: groups &PANEL and
// &DATA, angles in degrees, F77LIT off = double inputs).
#pragma once

#include <string>

#include "vlmfig/case.hpp"

namespace vlmfig::io {

// Throws std::invalid_argument when the case cannot be expressed in the 1990
// program (array limits, non-uniform spacing, reference switches, ...).
std::string write_namelist(const Case& c, const OperatingPoint& op);

}  // namespace vlmfig::io
