// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace penumbra::fuzz {

// What one input did. `error` is the engine's message when it refused the input. `broken` names a
// promise the engine made and did not keep (a bug); the libFuzzer entry points abort on it.
struct FuzzOutcome {
    bool accepted = false;
    std::string error;
    std::string broken;
};

using FuzzTarget = FuzzOutcome (*)(const uint8_t* data, size_t size);

// Each runs one input through the function the engine calls on a user's file and checks the
// promises of what comes back. None throws. The glTF and GLB targets write the input as
// input.gltf / input.glb into a scratch folder of this process, penumbra-fuzz-<pid> under /dev/shm
// (else the temp dir), removed at exit; it also holds triangle.bin and image.png, so that relative
// URIs have something to find. Nothing is written anywhere else.

// loadGltf() on a .gltf file.
FuzzOutcome fuzzGltf(const uint8_t* data, size_t size);
// loadGltf() on a .glb file.
FuzzOutcome fuzzGlb(const uint8_t* data, size_t size);
// decodeImage8(), what readImage8() and the glTF image callback decode with.
FuzzOutcome fuzzImage(const uint8_t* data, size_t size);
// parseScene() as loadSceneFile() calls it, then applySceneSettings() on the engine's full
// parameter set, then the serializeScene() round trip that the editor's save relies on.
FuzzOutcome fuzzScene(const uint8_t* data, size_t size);

// LLVMFuzzerTestOneInput's body: runs `target`, prints `broken` and aborts when it is set.
int runFuzzInput(FuzzTarget target, const uint8_t* data, size_t size);

} // namespace penumbra::fuzz
