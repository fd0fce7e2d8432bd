// report/dataset.hpp - validation data sets found by globbing
// validation_data/*/dataset.toml (schema: validation_data/README.md).
//
// A data set is read as rows of named cells (strings, exactly as written in
// the file). Row selection follows the schema's `when` conditions; the
// [[series]], [[exclude]] and [[report_separately]] rules are applied by
// classify(), never by editing the data. Adding a data set needs no code.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace vlmfig::report {

class DataSetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using Row = std::map<std::string, std::string>;

struct Condition {
  std::string column;
  std::string op;                   // == != < <= > >= in contains empty not_empty
  std::vector<std::string> values;  // one value, or the array of `in`
};

struct Rule {
  std::string id;           // [[series]] only
  std::string description;  // [[series]] only
  std::vector<Condition> when;
  std::string reason, source, basis, basis_reason;
};

struct DataSet {
  std::filesystem::path dir;
  std::string id, title, kind, source, secondary_source, data_file, format, layout;
  std::string quantity_column, value_column, table_key, trust, trust_reason;
  std::vector<std::string> columns;  // header (CSV) or first-seen field order (records)
  std::vector<Row> rows;
  std::vector<Rule> series, exclude, report_separately;
  std::map<std::string, double> uncertainty;  // <quantity>_abs / _rel numbers
  std::string uncertainty_reason, uncertainty_source;
  std::map<std::string, std::string> geometry, conditions;  // documentary keys as text
  // [development] (optional): whether the data set informed a modelling
  // choice of the project ("used": each choice it informed, in `informed`)
  // or is independent evidence ("held_out"); "not recorded" when absent.
  std::string development_status = "not recorded";
  std::vector<std::string> development_informed;
  std::string development_source;
  // [columns.<name>] keys as text (quantity, unit, role, alpha_deg, ...).
  std::map<std::string, std::map<std::string, std::string>> column_meta;
};

enum class RowStatus { compared, excluded, separate };

struct RowClass {
  RowStatus status = RowStatus::compared;
  int rule = -1;             // index into exclude or report_separately
  std::vector<int> series;   // indices of the series the row belongs to
};

// Every validation_data/*/dataset.toml, sorted by id. Throws DataSetError
// naming the file on a schema problem.
std::vector<DataSet> discover_datasets(const std::filesystem::path& validation_dir);
DataSet load_dataset(const std::filesystem::path& dataset_toml);

bool matches(const Condition& c, const Row& row);
bool matches(const std::vector<Condition>& when, const Row& row);  // AND
std::vector<RowClass> classify(const DataSet& ds);

// Cell as a number (nullopt when empty or not a number).
std::optional<double> number(const Row& row, const std::string& column);
std::string cell(const Row& row, const std::string& column);

// "column op value AND ..." for the report.
std::string describe(const std::vector<Condition>& when);

}  // namespace vlmfig::report
