// locosim — a sweep's one table: a row per point.
// Owns: the table of a sweep (`locosim sweep`, `locosim sweep --collect`, `locosim summarize
// DIR`): columns point, status, the swept parameters (as set; `variant` as control:drive), file
// (relative to the sweep's directory, so the tables of the same sweep run in two places are
// equal), error, then the comparison figures of each done point's /summary (io/run_summary_table.h:
// scalar figures, then per-axle ones; nan where a point has no result), and its provenance header
// (the program, the sweep, its swept columns, the counts by state).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "io/run_summary_table.h"
#include "studies/sweep_directory.h"

namespace locosim {

struct SweepTable {
  RunSummaryTable table;  ///< columns and cells as written
  std::vector<std::pair<std::string, std::string>> header;
};

/// The table of `plan` in `directory` with the points' `statuses` (plan order). Reads every done
/// point's result file; throws ConfigError naming a result file that cannot be read.
SweepTable buildSweepTable(const SweepPlan& plan, const SweepDirectory& directory, const std::vector<PointStatus>& statuses);

/// Writes DIR/<name>_summary.csv and .md (both complete before either is published); returns the CSV path.
std::string writeSweepTable(const SweepTable& table, const SweepPlan& plan, const SweepDirectory& directory);

}  // namespace locosim
