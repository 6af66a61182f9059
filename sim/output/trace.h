#pragma once
// trace.csv: one row per tick (DESIGN.md "Metrics and outputs"), built in memory and written
// atomically at the end. Rows are formatted with fixed precision so the bytes are deterministic.

#include <string>

#include "sim/world.h"

namespace jointsim::sim {

class TraceWriter {
 public:
  /// Reserves room for the whole run so appending does not reallocate per tick.
  explicit TraceWriter(int64_t ticks);
  static const char* Header();
  void Append(const World& world);
  const std::string& csv() const { return csv_; }

 private:
  std::string csv_;
};

}  // namespace jointsim::sim
