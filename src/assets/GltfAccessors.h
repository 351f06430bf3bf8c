// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace penumbra {

// Overflow-checked byte-range tests and decoding of glTF accessors. Messages name the glTF
// objects ("bufferViews[1]") but not the file; callers add the file and the accessor's use.

// Describes why bufferViews[index] does not fit its buffer, or "" when it does.
std::string bufferViewProblem(const tinygltf::Model& model, int index);

// Describes why accessors[index] would read outside its buffer views (dense and sparse parts),
// or "" when every byte it reads is in range. Only SCALAR and VECn types are accepted.
std::string accessorProblem(const tinygltf::Model& model, int index);

// Components per element of an accessor type (SCALAR 1, VEC2 2, ...), 0 for other types.
uint32_t accessorComponents(int type);

// Precondition: accessorProblem(model, index).empty(). Returns count * components floats;
// normalized integers map to [0, 1] (unsigned) or [-1, 1] (signed), as glTF specifies.
std::vector<float> readAccessorFloats(const tinygltf::Model& model, int index);

// Precondition: accessorProblem(model, index).empty() and an unsigned integer SCALAR accessor.
std::vector<uint32_t> readAccessorIndices(const tinygltf::Model& model, int index);

} // namespace penumbra
