// A CSV table whose header and rows come from one column list, so the two cannot drift apart
// (csi-train's log.csv and eval.csv). Each column has its number of decimals; rows are
// formatted as printf's "%.Nf" would.
#pragma once

#include <string>
#include <vector>

namespace csi::core {

struct CsvColumn {
  std::string name;
  int decimals = 6;  // 0 for counts (iteration, env steps)
};

class CsvTable {
 public:
  CsvTable() = default;
  explicit CsvTable(std::vector<CsvColumn> columns) : columns_(std::move(columns)) {}

  void Add(const std::string& name, int decimals = 6) { columns_.push_back({name, decimals}); }
  std::string Header() const;  // names joined by commas, no newline
  // One row, no newline; throws std::logic_error unless there is one value per column.
  std::string Row(const std::vector<double>& values) const;
  size_t size() const { return columns_.size(); }

 private:
  std::vector<CsvColumn> columns_;
};

}  // namespace csi::core
