// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Handle.h"

namespace penumbra {

struct BufferTag;
struct TextureTag;
struct SamplerTag;
struct MeshTag;
struct MaterialTag;

using BufferHandle = Handle<BufferTag>;
using TextureHandle = Handle<TextureTag>;
using SamplerHandle = Handle<SamplerTag>;
using MeshHandle = Handle<MeshTag>;
using MaterialHandle = Handle<MaterialTag>;

} // namespace penumbra
