// SPDX-License-Identifier: MIT
#include "FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return penumbra::fuzz::runFuzzInput(penumbra::fuzz::fuzzScene, data, size);
}
