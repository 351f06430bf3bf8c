// SPDX-License-Identifier: MIT
#include "bench/Experiment.h"

namespace penumbra {

std::unique_ptr<Experiment> makeGerstnerExperiment();
std::unique_ptr<Experiment> makeShadowBiasExperiment();
std::unique_ptr<Experiment> makeShadowExperiment();
std::unique_ptr<Experiment> makeCascadeExperiment();
std::unique_ptr<Experiment> makePenumbraExperiment();
std::unique_ptr<Experiment> makeTonemapExperiment();
std::unique_ptr<Experiment> makeBrdfExperiment();
std::unique_ptr<Experiment> makeAtmosphereExperiment();
std::unique_ptr<Experiment> makeIblExperiment();
std::unique_ptr<Experiment> makeLightsExperiment();
std::unique_ptr<Experiment> makeRasterComputeExperiment();
std::unique_ptr<Experiment> makeQualityExperiment();
std::unique_ptr<Experiment> makeFloorExperiment();
std::unique_ptr<Experiment> makeContentExperiment();
std::unique_ptr<Experiment> makeReferenceExperiment();
std::unique_ptr<Experiment> makeAmbientExperiment();
std::unique_ptr<Experiment> makeConvergenceExperiment();
std::unique_ptr<Experiment> makeExposureExperiment();

std::vector<std::unique_ptr<Experiment>> makeExperiments() {
    std::vector<std::unique_ptr<Experiment>> out;
    out.push_back(makeShadowExperiment());
    out.push_back(makeCascadeExperiment());
    out.push_back(makePenumbraExperiment());
    out.push_back(makeShadowBiasExperiment());
    out.push_back(makeGerstnerExperiment());
    out.push_back(makeTonemapExperiment());
    out.push_back(makeBrdfExperiment());
    out.push_back(makeAtmosphereExperiment());
    out.push_back(makeIblExperiment());
    out.push_back(makeLightsExperiment());
    out.push_back(makeRasterComputeExperiment());
    out.push_back(makeQualityExperiment());
    out.push_back(makeFloorExperiment());
    out.push_back(makeContentExperiment());
    out.push_back(makeReferenceExperiment());
    out.push_back(makeAmbientExperiment());
    out.push_back(makeConvergenceExperiment());
    out.push_back(makeExposureExperiment());
    return out;
}

} // namespace penumbra
