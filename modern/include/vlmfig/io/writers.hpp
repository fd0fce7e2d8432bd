// io/writers.hpp - JSON ("vlmfig-result/1"), CSV and table writers.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "vlmfig/analysis.hpp"

namespace vlmfig::io {

inline constexpr const char* kResultSchema = "vlmfig-result/1";

nlohmann::json to_json(const Result& r);
std::string write_json(const Result& r);
std::string write_csv(const Result& r);
std::string write_table(const Result& r);

}  // namespace vlmfig::io
