// SPDX-License-Identifier: MIT
#include "bench/BenchReport.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <sys/wait.h>

namespace penumbra {
namespace {

const char* kPasses[kBenchPasses] = {"shadow", "scene", "post", "overlay", "prepass", "lightcull", "lighting", "sky"};

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

// The settings that differ between rows, as "key=value" with the key's last segment.
std::string label(const BenchRow& row, const std::vector<BenchRow>& all) {
    std::string s;
    for (size_t i = 0; i < row.settings.size(); ++i) {
        const auto& [k, v] = row.settings[i];
        const bool varies = std::any_of(all.begin(), all.end(), [&](const BenchRow& o) {
            return i < o.settings.size() && o.settings[i].second != v;
        });
        if (!varies) continue;
        s += (s.empty() ? "" : " ") + k.substr(k.rfind('.') + 1) + "=" + v;
    }
    return s;
}

} // namespace

std::string benchDate() {
    const std::time_t t = std::time(nullptr);
    char buf[16];
    std::strftime(buf, sizeof(buf), "%Y-%m-%d", std::gmtime(&t));
    return buf;
}

Status writeBenchCsv(const std::string& path, const std::string& device, const std::string& date, uint32_t width,
                     uint32_t height, const std::vector<BenchRow>& rows) {
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    std::ofstream out(path, std::ios::trunc);
    if (!out) return Error{path + ": cannot write the CSV file"};
    std::vector<std::string> settingKeys, metricKeys;
    for (const BenchRow& r : rows) {
        for (const auto& [k, v] : r.settings)
            if (std::find(settingKeys.begin(), settingKeys.end(), k) == settingKeys.end()) settingKeys.push_back(k);
        for (const auto& [k, v] : r.metrics)
            if (std::find(metricKeys.begin(), metricKeys.end(), k) == metricKeys.end()) metricKeys.push_back(k);
    }
    out << "device,date,width,height";
    for (const auto& k : settingKeys) out << ',' << k;
    for (const char* p : kPasses) out << ",gpu_" << p << "_median_ms,gpu_" << p << "_p95_ms";
    out << ",gpu_total_median_ms,gpu_total_p95_ms,cpu_median_ms,cpu_p95_ms,frames";
    for (const auto& k : metricKeys) out << ',' << k;
    out << '\n';
    char buf[64];
    auto num = [&](double v) {
        std::snprintf(buf, sizeof(buf), "%.6g", v);
        return std::string(buf);
    };
    for (const BenchRow& r : rows) {
        out << csvField(device) << ',' << date << ',' << width << ',' << height;
        for (const auto& k : settingKeys) {
            std::string v;
            for (const auto& [rk, rv] : r.settings)
                if (rk == k) v = rv;
            out << ',' << csvField(v);
        }
        for (size_t p = 0; p < kBenchPasses; ++p) out << ',' << num(r.gpuMedianMs[p]) << ',' << num(r.gpuP95Ms[p]);
        out << ',' << num(r.gpuTotalMedianMs) << ',' << num(r.gpuTotalP95Ms) << ',' << num(r.cpuMedianMs) << ','
            << num(r.cpuP95Ms) << ',' << r.frames;
        for (const auto& k : metricKeys) out << ',' << num(r.metric(k));
        out << '\n';
    }
    if (!out) return Error{path + ": write failed"};
    return {};
}

namespace {
double xValue(const BenchRow& r, const std::string& xMetric) {
    return xMetric.empty() ? r.gpuTotalMedianMs : r.metric(xMetric);
}
} // namespace

std::vector<size_t> paretoFront(const std::vector<BenchRow>& rows, const std::string& xMetric, const std::string& yMetric) {
    std::vector<size_t> order(rows.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        if (xValue(rows[a], xMetric) != xValue(rows[b], xMetric)) return xValue(rows[a], xMetric) < xValue(rows[b], xMetric);
        return rows[a].metric(yMetric) < rows[b].metric(yMetric);
    });
    std::vector<size_t> front;
    double best = 1e300;
    for (size_t i : order)
        if (rows[i].metric(yMetric) < best) {
            best = rows[i].metric(yMetric);
            front.push_back(i);
        }
    return front;
}

namespace {

std::string settingValue(const BenchRow& r, const std::string& key) {
    for (const auto& [k, v] : r.settings)
        if (k == key) return v;
    return {};
}

// One line per value of chart.seriesKey: x = chart.xMetric (or the frame time), y = chart.yMetric.
std::string writeSeries(const std::string& pngPath, const ChartSpec& chart, const std::vector<BenchRow>& rows,
                        std::vector<std::string>& files) {
    std::vector<std::string> values;
    for (const BenchRow& r : rows)
        if (std::find(values.begin(), values.end(), settingValue(r, chart.seriesKey)) == values.end())
            values.push_back(settingValue(r, chart.seriesKey));
    std::string plot = "plot ";
    for (size_t i = 0; i < values.size(); ++i) {
        std::vector<std::pair<double, double>> points;
        for (const BenchRow& r : rows)
            if (settingValue(r, chart.seriesKey) == values[i]) points.push_back({xValue(r, chart.xMetric), r.metric(chart.yMetric)});
        std::sort(points.begin(), points.end());
        const std::string path = pngPath + "." + std::to_string(i) + ".dat";
        std::ofstream data(path);
        for (auto [x, y] : points) data << x << ' ' << y << '\n';
        files.push_back(path);
        plot += std::string(i ? ", \\\n     " : "") + "'" + path + "' using 1:2 with linespoints lw 2 pt 7 title '" +
                values[i] + "'";
    }
    return plot + "\n";
}

} // namespace

Status writeBenchChart(const std::string& pngPath, const ChartSpec& chart, const std::string& device,
                       const std::vector<BenchRow>& rows) {
    if (!chart.seriesKey.empty()) {
        const std::string scriptPath = pngPath + ".gp";
        std::vector<std::string> files;
        const std::string plot = writeSeries(pngPath, chart, rows, files);
        std::ofstream gp(scriptPath);
        gp << "set terminal pngcairo size 1100,700 font 'sans,10'\n"
           << "set output '" << pngPath << "'\n"
           << "set title \"" << chart.title << "\\n" << device << "\"\n"
           << "set xlabel \"" << chart.xLabel << "\"\nset ylabel \"" << chart.yLabel << "\"\n"
           << "set grid\nset key top left\n" << (chart.logY ? "set logscale y\n" : "")
           << (chart.logX ? "set logscale x 2\n" : "") << plot;
        gp.close();
        const int rc = std::system(("gnuplot '" + scriptPath + "' 2>&1").c_str());
        if (rc != 0) return Error{"gnuplot failed (exit " + std::to_string(WEXITSTATUS(rc)) + ") for " + scriptPath};
        std::error_code ec;
        for (const std::string& f : files) std::filesystem::remove(f, ec);
        std::filesystem::remove(scriptPath, ec);
        return {};
    }
    const std::string dataPath = pngPath + ".dat", frontPath = pngPath + ".front.dat", scriptPath = pngPath + ".gp";
    {
        std::ofstream data(dataPath), front(frontPath);
        for (const BenchRow& r : rows) data << xValue(r, chart.xMetric) << ' ' << r.metric(chart.yMetric) << '\n';
        // Only the Pareto points are labelled: a label on every point is unreadable.
        for (size_t i : paretoFront(rows, chart.xMetric, chart.yMetric))
            front << xValue(rows[i], chart.xMetric) << ' ' << rows[i].metric(chart.yMetric) << " \""
                  << label(rows[i], rows) << "\"\n";
        if (!data || !front) return Error{pngPath + ": cannot write the chart data"};
    }
    std::ofstream gp(scriptPath);
    gp << "set terminal pngcairo size 1100,700 font 'sans,10'\n"
       << "set output '" << pngPath << "'\n"
       << "set title \"" << chart.title << "\\n" << device << "\"\n"
       << "set xlabel \"" << chart.xLabel << "\"\nset ylabel \"" << chart.yLabel << "\"\n"
       << "set grid\nset key top right\n"
       << (chart.logY ? "set logscale y\n" : "")
       << "plot '" << dataPath << "' using 1:2 with points pt 7 ps 1 lc rgb '#3060c0' title 'settings', \\\n"
       << "     '" << frontPath << "' using 1:2 with linespoints lw 2 pt 6 ps 2 lc rgb '#d03020' title 'Pareto front', \\\n"
       << "     '" << frontPath << "' using 1:2:3 with labels font ',8' offset 0.8,0.8 left notitle\n";
    gp.close();
    const std::string cmd = "gnuplot '" + scriptPath + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    if (rc != 0) return Error{"gnuplot failed (exit " + std::to_string(WEXITSTATUS(rc)) + ") for " + scriptPath};
    std::error_code ec;
    std::filesystem::remove(dataPath, ec);
    std::filesystem::remove(frontPath, ec);
    std::filesystem::remove(scriptPath, ec);
    return {};
}

} // namespace penumbra
