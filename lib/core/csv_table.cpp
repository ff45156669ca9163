#include "core/csv_table.h"

#include <cstdio>
#include <stdexcept>

namespace csi::core {

std::string CsvTable::Header() const {
  std::string header;
  for (size_t i = 0; i < columns_.size(); ++i) header += (i ? "," : "") + columns_[i].name;
  return header;
}

std::string CsvTable::Row(const std::vector<double>& values) const {
  if (values.size() != columns_.size()) {
    throw std::logic_error("CSV row of " + std::to_string(values.size()) + " values for " +
                           std::to_string(columns_.size()) + " columns");
  }
  std::string row;
  char cell[64];
  for (size_t i = 0; i < values.size(); ++i) {
    std::snprintf(cell, sizeof cell, "%s%.*f", i ? "," : "", columns_[i].decimals, values[i]);
    row += cell;
  }
  return row;
}

}  // namespace csi::core
