// SPDX-License-Identifier: MIT
#pragma once
#include "bench/BenchTypes.h"
#include "penumbra/core/Result.h"

#include <memory>
#include <string>
#include <vector>

namespace penumbra {

class BenchContext;

// A speed-against-accuracy sweep. setUp() builds its scene once; run() measures one case.
class Experiment {
public:
    virtual ~Experiment() = default;
    virtual std::string name() const = 0;
    virtual std::string description() const = 0;
    // Each case is a list of parameter settings (keys of the ParameterRegistry or the
    // experiment's own "x.*" keys).
    virtual std::vector<std::vector<std::pair<std::string, std::string>>> cases(bool quick) const = 0;
    virtual Status setUp(BenchContext& context) = 0;
    virtual Status run(BenchContext& context, BenchRow& row) = 0;
    // Non-empty: the applied case is not measured on this device, for this reason (no row).
    virtual std::string skipReason(BenchContext&) const { return {}; }
    // After the last case, with every measured row (the quality experiment stores its profile).
    virtual Status finish(BenchContext&, const std::vector<BenchRow>&) { return {}; }
    // Releases what setUp() created.
    virtual void tearDown(BenchContext& context) = 0;
    virtual ChartSpec chart() const = 0;
};

std::vector<std::unique_ptr<Experiment>> makeExperiments();

} // namespace penumbra
