// SPDX-License-Identifier: MIT
#include "bench/BenchRunner.h"

#include "app/CommandLine.h"
#include "bench/BenchContext.h"
#include "bench/BenchReport.h"
#include "bench/Experiment.h"

#include <chrono>
#include <cstdio>

namespace penumbra {
namespace {

std::string describe(const std::vector<std::pair<std::string, std::string>>& settings) {
    std::string s;
    for (const auto& [k, v] : settings) s += (s.empty() ? "" : " ") + k + "=" + v;
    return s;
}

int runOne(Experiment& experiment, const BenchOptions& options, Log& log, RenderContext& render) {
    BenchContext context(log, render, options);
    if (Status s = experiment.setUp(context); !s) {
        std::fprintf(stderr, "penumbra: --bench %s: %s\n", experiment.name().c_str(), s.error().message.c_str());
        return kExitFailure;
    }
    const auto cases = experiment.cases(options.quick);
    std::vector<BenchRow> rows;
    const auto start = std::chrono::steady_clock::now();
    for (size_t i = 0; i < cases.size(); ++i) {
        if (Status s = context.applyCase(cases[i]); !s) {
            std::fprintf(stderr, "penumbra: --bench %s: case %zu: %s\n", experiment.name().c_str(), i, s.error().message.c_str());
            experiment.tearDown(context);
            return kExitUsage;
        }
        if (const std::string why = experiment.skipReason(context); !why.empty()) {
            std::printf("[%s %zu/%zu] %s: skipped: %s\n", experiment.name().c_str(), i + 1, cases.size(),
                        describe(cases[i]).c_str(), why.c_str());
            continue;
        }
        BenchRow row;
        row.settings = cases[i];
        if (Status s = experiment.run(context, row); !s) {
            std::fprintf(stderr, "penumbra: --bench %s: %s\n", experiment.name().c_str(), s.error().message.c_str());
            experiment.tearDown(context);
            return kExitFailure;
        }
        std::string metrics;
        char buf[96];
        for (const auto& [k, v] : row.metrics) {
            std::snprintf(buf, sizeof(buf), " %s=%.4g", k.c_str(), v);
            metrics += buf;
        }
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf("[%s %zu/%zu %.0fs] %s: gpu %.3f ms (p95 %.3f)%s\n", experiment.name().c_str(), i + 1, cases.size(),
                    elapsed, describe(cases[i]).c_str(), row.gpuTotalMedianMs, row.gpuTotalP95Ms, metrics.c_str());
        std::fflush(stdout);
        rows.push_back(std::move(row));
    }
    const Status finished = experiment.finish(context, rows);
    experiment.tearDown(context);
    if (!finished) {
        std::fprintf(stderr, "penumbra: --bench %s: %s\n", experiment.name().c_str(), finished.error().message.c_str());
        return kExitFailure;
    }
    const std::string base = options.outDir + "/" + experiment.name();
    if (Status s = writeBenchCsv(base + ".csv", render.deviceName(), benchDate(), render.targetWidth(), render.targetHeight(), rows);
        !s) {
        std::fprintf(stderr, "penumbra: %s\n", s.error().message.c_str());
        return kExitFailure;
    }
    // The chart is a convenience: without gnuplot (GPU machines without Debian packages) the CSV
    // stands, and the kept .gp script draws the chart later wherever gnuplot exists.
    if (Status s = writeBenchChart(base + ".png", experiment.chart(), render.deviceName(), rows); !s) {
        std::fprintf(stderr, "penumbra: chart skipped: %s (run gnuplot on %s.png.gp later)\n", s.error().message.c_str(),
                     base.c_str());
        std::printf("wrote %s.csv\n", base.c_str());
        return kExitSuccess;
    }
    std::printf("wrote %s.csv and %s.png\n", base.c_str(), base.c_str());
    return kExitSuccess;
}

} // namespace

int runBench(const BenchOptions& options, Log& log) {
    auto experiments = makeExperiments();
    if (options.experiment == "list") {
        for (const auto& e : experiments) std::printf("%-12s %s\n", e->name().c_str(), e->description().c_str());
        return kExitSuccess;
    }
    std::vector<Experiment*> selected;
    for (const auto& e : experiments)
        if (options.experiment == "all" || options.experiment == e->name()) selected.push_back(e.get());
    if (selected.empty()) {
        std::string names;
        for (const auto& e : experiments) names += (names.empty() ? "" : ", ") + e->name();
        std::fprintf(stderr, "penumbra: --bench: unknown experiment '%s' (experiments: %s, all, list)\n",
                     options.experiment.c_str(), names.c_str());
        return kExitUsage;
    }
    RenderConfig config{.width = options.width, .height = options.height, .validation = options.validation,
                        .deviceSubstring = options.device,
                        .lightingProfiles = loadInstalledLightingProfiles(log)};
    auto render = RenderContext::create(config, log);
    if (!render) {
        std::fprintf(stderr, "penumbra: %s\n", render.error().message.c_str());
        return render.error().message.rfind("--", 0) == 0 ? kExitUsage : kExitFailure;
    }
    std::printf("bench on %s at %ux%u (%s)\n", (*render)->deviceName().c_str(), options.width, options.height,
                options.quick ? "quick" : "full");
    for (Experiment* e : selected)
        if (int rc = runOne(*e, options, log, **render); rc != kExitSuccess) return rc;
    (*render)->waitIdle();
    if ((*render)->validationMessageCount() > 0) return kExitValidation;
    return kExitSuccess;
}

} // namespace penumbra
