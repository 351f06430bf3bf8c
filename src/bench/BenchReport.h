// SPDX-License-Identifier: MIT
#pragma once
#include "bench/BenchTypes.h"
#include "penumbra/core/Result.h"

#include <string>
#include <vector>

namespace penumbra {

// CSV: device, date, size, the settings, GPU ms per pass (median, p95), totals, CPU ms, metrics.
// Today's date in UTC, YYYY-MM-DD: the date column of CSV files and profiles.
std::string benchDate();

Status writeBenchCsv(const std::string& path, const std::string& device, const std::string& date, uint32_t width,
                     uint32_t height, const std::vector<BenchRow>& rows);
// Indices of the rows on the Pareto front of (x = GPU total median, y = metric), lower is better.
// xMetric empty: x is the GPU frame time.
std::vector<size_t> paretoFront(const std::vector<BenchRow>& rows, const std::string& xMetric, const std::string& yMetric);
// Frame time against the chart's metric with the Pareto front marked, drawn by gnuplot.
Status writeBenchChart(const std::string& pngPath, const ChartSpec& chart, const std::string& device,
                       const std::vector<BenchRow>& rows);

} // namespace penumbra
