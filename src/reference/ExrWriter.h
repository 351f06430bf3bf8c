// SPDX-License-Identifier: MIT
#pragma once
// Linear HDR output of the path tracer as OpenEXR, readable by any HDR viewer.
#include "penumbra/core/Image.h"
#include "penumbra/core/Result.h"

#include <string>

namespace penumbra {

// Writes `image` as 32-bit float channels R, G, B, A (ZIP compressed; 32-bit because a directly
// seen sun disc exceeds half float's 65504). With `standardError` (same size), also the layer
// stderr.R, stderr.G, stderr.B and stderr.Y from its R, G, B and A, as PathTracedImage holds
// them. Creates missing parent folders and writes through a temporary file renamed over `path`.
// Errors name the path and the reason.
Status writeExr(const std::string& path, const ImageF& image, const ImageF* standardError = nullptr);

} // namespace penumbra
