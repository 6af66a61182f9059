#pragma once
// CSV files whose header and rows come from one column list: each column is a name and the
// function that formats its cell from a row struct, so the two can never drift apart. Cells are
// formatted with fixed precision so the bytes are deterministic; NaN (and a negative id where a
// column says so) is an empty cell.

#include <cstdio>
#include <span>
#include <string>

namespace jointsim::sim {

template <class Row>
struct CsvColumn {
  const char* name;
  void (*append)(const Row& row, std::string& out);
};

/// Appends value with `decimals` digits after the point ("%.*f"); NaN gives an empty cell.
inline void AppendFixed(std::string& out, double value, int decimals) {
  if (value != value) return;  // NaN
  char cell[64];
  const int n = std::snprintf(cell, sizeof cell, "%.*f", decimals, value);
  out.append(cell, static_cast<size_t>(n));
}

/// Appends value with 17 significant digits ("%.17g"): reads back to the same double.
inline void AppendExact(std::string& out, double value) {
  if (value != value) return;
  char cell[64];
  const int n = std::snprintf(cell, sizeof cell, "%.17g", value);
  out.append(cell, static_cast<size_t>(n));
}

/// Appends an integer; ids below zero (none) give an empty cell when empty_if_negative.
inline void AppendInt(std::string& out, long long value, bool empty_if_negative = false) {
  if (empty_if_negative && value < 0) return;
  out += std::to_string(value);
}

template <class Row>
std::string CsvHeader(std::span<const CsvColumn<Row>> columns) {
  std::string header;
  for (size_t i = 0; i < columns.size(); ++i) {
    if (i > 0) header += ',';
    header += columns[i].name;
  }
  header += '\n';
  return header;
}

template <class Row>
void AppendCsvRow(std::span<const CsvColumn<Row>> columns, const Row& row, std::string& out) {
  for (size_t i = 0; i < columns.size(); ++i) {
    if (i > 0) out += ',';
    columns[i].append(row, out);
  }
  out += '\n';
}

}  // namespace jointsim::sim
