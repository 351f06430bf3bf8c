// SPDX-License-Identifier: MIT
#include "app/App.h"
#include "app/DemoScenes.h"
#include "app/SceneLoader.h"
#include "bench/BenchRunner.h"

#include <cstdio>

int main(int argc, char** argv) {
    using namespace penumbra;
    auto options = parseCommandLine(argc, argv);
    if (!options) {
        std::fprintf(stderr, "penumbra: %s\n", options.error().message.c_str());
        return kExitUsage;
    }
    if (options->help) {
        std::printf("%s", commandLineUsage().c_str());
        return kExitSuccess;
    }
    if (options->listScenes) {
        for (const auto& s : availableScenes()) std::printf("%s\n", s.c_str());
        return kExitSuccess;
    }
    if (options->listDevices) {
        Log log;
        auto devices = RenderContext::listDevices(log);
        if (!devices) {
            std::fprintf(stderr, "penumbra: %s\n", devices.error().message.c_str());
            return kExitFailure;
        }
        for (const auto& d : *devices) std::printf("%s\n", d.c_str());
        return kExitSuccess;
    }
    if (!options->bench.empty()) {
        Log log;
        log.setEchoLevel(LogLevel::Warning);
        BenchOptions bench{.experiment = options->bench,
                           .outDir = options->out,
                           .width = options->width,
                           .height = options->height,
                           .device = options->device,
                           .quick = options->quick,
                           .validation = options->validation,
                           .scene = options->scene,
                           .saveProfile = options->saveProfile};
        if (bench.quick) {
            bench.warmupFrames = 2;
            bench.measuredFrames = 5;
        }
        return runBench(bench, log);
    }
    App app(std::move(*options));
    return app.run();
}
