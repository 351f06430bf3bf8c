// SPDX-License-Identifier: MIT
#include "assets/GltfAccessors.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <limits>

namespace penumbra {
namespace {

constexpr uint64_t kMaxCount = std::numeric_limits<uint32_t>::max();

std::string indexed(const char* array, int64_t index) {
    return std::string(array) + "[" + std::to_string(index) + "]";
}

uint32_t componentSize(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0; // INT and DOUBLE are not glTF 2.0 component types
    }
}

bool isUnsignedIntegerType(int componentType) {
    return componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
           componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
           componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

// Where one accessor's elements (or one sparse part's) sit in memory.
struct Layout {
    const uint8_t* base = nullptr;
    uint64_t stride = 0;
    int componentType = 0;
    uint32_t componentBytes = 0;
    bool normalized = false;
};

uint32_t readUnsigned(const uint8_t* p, int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, sizeof v);
        return v;
    }
    default: {
        uint32_t v;
        std::memcpy(&v, p, sizeof v);
        return v;
    }
    }
}

float readFloat(const uint8_t* p, int componentType, bool normalized) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float v;
        std::memcpy(&v, p, sizeof v);
        return v;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        auto v = int8_t(*p);
        return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v;
        std::memcpy(&v, p, sizeof v);
        return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? float(*p) / 255.0f : float(*p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, sizeof v);
        return normalized ? float(v) / 65535.0f : float(v);
    }
    default: return float(readUnsigned(p, componentType));
    }
}

// "" when [byteOffset, byteOffset + (count - 1) * stride + elementBytes) lies in bufferViews[view].
std::string rangeProblem(const tinygltf::Model& model, int view, uint64_t byteOffset, uint64_t count,
                         uint64_t stride, uint64_t elementBytes) {
    std::string problem = bufferViewProblem(model, view);
    if (!problem.empty()) return problem;
    const uint64_t length = model.bufferViews[size_t(view)].byteLength;
    uint64_t span = 0;
    uint64_t end = 0;
    if (__builtin_mul_overflow(stride, count - 1, &span) || __builtin_add_overflow(span, elementBytes, &span) ||
        __builtin_add_overflow(span, byteOffset, &end)) {
        return "byte range overflows: byteOffset " + std::to_string(byteOffset) + " + stride " +
               std::to_string(stride) + " * (count " + std::to_string(count) + " - 1) + element size " +
               std::to_string(elementBytes);
    }
    if (end > length) {
        return "byte range " + std::to_string(byteOffset) + ".." + std::to_string(end) + " exceeds " +
               indexed("bufferViews", view) + " length " + std::to_string(length);
    }
    return {};
}

Layout denseLayout(const tinygltf::Model& model, const tinygltf::Accessor& accessor) {
    const tinygltf::BufferView& view = model.bufferViews[size_t(accessor.bufferView)];
    const tinygltf::Buffer& buffer = model.buffers[size_t(view.buffer)];
    Layout layout;
    layout.componentType = accessor.componentType;
    layout.componentBytes = componentSize(accessor.componentType);
    layout.normalized = accessor.normalized;
    const uint64_t elementBytes = uint64_t(layout.componentBytes) * accessorComponents(accessor.type);
    layout.stride = view.byteStride != 0 ? view.byteStride : elementBytes;
    layout.base = buffer.data.data() + view.byteOffset + accessor.byteOffset;
    return layout;
}

const uint8_t* viewData(const tinygltf::Model& model, int view, int byteOffset) {
    const tinygltf::BufferView& bufferView = model.bufferViews[size_t(view)];
    return model.buffers[size_t(bufferView.buffer)].data.data() + bufferView.byteOffset + size_t(byteOffset);
}

std::string sparseProblem(const tinygltf::Model& model, const tinygltf::Accessor& accessor,
                          uint64_t elementBytes) {
    const auto& sparse = accessor.sparse;
    if (sparse.count < 1 || uint64_t(sparse.count) > accessor.count) {
        return "sparse.count " + std::to_string(sparse.count) + " outside 1..count " +
               std::to_string(accessor.count);
    }
    if (!isUnsignedIntegerType(sparse.indices.componentType)) {
        return "sparse.indices.componentType " + std::to_string(sparse.indices.componentType) +
               " is not an unsigned integer type";
    }
    if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) return "sparse byteOffset is negative";
    const uint32_t indexBytes = componentSize(sparse.indices.componentType);
    const auto count = uint64_t(sparse.count);
    std::string problem = rangeProblem(model, sparse.indices.bufferView, uint64_t(sparse.indices.byteOffset),
                                       count, indexBytes, indexBytes);
    if (!problem.empty()) return "sparse.indices: " + problem;
    problem = rangeProblem(model, sparse.values.bufferView, uint64_t(sparse.values.byteOffset), count,
                           elementBytes, elementBytes);
    if (!problem.empty()) return "sparse.values: " + problem;
    const uint8_t* indices = viewData(model, sparse.indices.bufferView, sparse.indices.byteOffset);
    for (uint64_t k = 0; k < count; ++k) {
        const uint32_t target = readUnsigned(indices + k * indexBytes, sparse.indices.componentType);
        if (target >= accessor.count) {
            return "sparse.indices[" + std::to_string(k) + "] = " + std::to_string(target) + " >= count " +
                   std::to_string(accessor.count);
        }
    }
    return {};
}

// Calls sink(elementIndex, elementPointer, layout) for every dense, then every sparse element.
template <class Sink>
void forEachElement(const tinygltf::Model& model, const tinygltf::Accessor& accessor, Sink&& sink) {
    if (accessor.bufferView >= 0) {
        const Layout layout = denseLayout(model, accessor);
        for (uint64_t i = 0; i < accessor.count; ++i) sink(i, layout.base + i * layout.stride, layout);
    }
    if (!accessor.sparse.isSparse) return;
    const auto& sparse = accessor.sparse;
    Layout values;
    values.componentType = accessor.componentType;
    values.componentBytes = componentSize(accessor.componentType);
    values.normalized = accessor.normalized;
    values.stride = uint64_t(values.componentBytes) * accessorComponents(accessor.type);
    values.base = viewData(model, sparse.values.bufferView, sparse.values.byteOffset);
    const uint8_t* indices = viewData(model, sparse.indices.bufferView, sparse.indices.byteOffset);
    const uint32_t indexBytes = componentSize(sparse.indices.componentType);
    for (uint64_t k = 0; k < uint64_t(sparse.count); ++k) {
        const uint32_t target = readUnsigned(indices + k * indexBytes, sparse.indices.componentType);
        sink(uint64_t(target), values.base + k * values.stride, values);
    }
}

} // namespace

uint32_t accessorComponents(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;
    }
}

std::string bufferViewProblem(const tinygltf::Model& model, int index) {
    if (index < 0 || size_t(index) >= model.bufferViews.size()) {
        return indexed("bufferViews", index) + " does not exist";
    }
    const tinygltf::BufferView& view = model.bufferViews[size_t(index)];
    if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size()) {
        return indexed("bufferViews", index) + ".buffer = " + std::to_string(view.buffer) + " does not exist";
    }
    if (view.byteLength == 0) return indexed("bufferViews", index) + " has byteLength 0";
    const uint64_t size = model.buffers[size_t(view.buffer)].data.size();
    uint64_t end = 0;
    if (__builtin_add_overflow(uint64_t(view.byteOffset), uint64_t(view.byteLength), &end)) {
        return indexed("bufferViews", index) + " byteOffset " + std::to_string(view.byteOffset) +
               " + byteLength " + std::to_string(view.byteLength) + " overflows";
    }
    if (end > size) {
        return indexed("bufferViews", index) + " byte range " + std::to_string(view.byteOffset) + ".." +
               std::to_string(end) + " exceeds " + indexed("buffers", view.buffer) + " length " +
               std::to_string(size);
    }
    return {};
}

std::string accessorProblem(const tinygltf::Model& model, int index) {
    if (index < 0 || size_t(index) >= model.accessors.size()) {
        return indexed("accessors", index) + " does not exist";
    }
    const tinygltf::Accessor& accessor = model.accessors[size_t(index)];
    const uint32_t componentBytes = componentSize(accessor.componentType);
    if (componentBytes == 0) {
        return "componentType " + std::to_string(accessor.componentType) + " is not a glTF 2.0 component type";
    }
    const uint32_t components = accessorComponents(accessor.type);
    if (components == 0) return "matrix accessors are not supported here";
    if (accessor.count == 0) return "count is 0";
    if (accessor.count > kMaxCount) return "count " + std::to_string(accessor.count) + " exceeds 4294967295";
    const uint64_t elementBytes = uint64_t(componentBytes) * components;
    if (accessor.bufferView >= 0) {
        std::string problem = bufferViewProblem(model, accessor.bufferView);
        if (!problem.empty()) return problem;
        const uint64_t declaredStride = model.bufferViews[size_t(accessor.bufferView)].byteStride;
        if (declaredStride != 0 && declaredStride < elementBytes) {
            return indexed("bufferViews", accessor.bufferView) + " byteStride " + std::to_string(declaredStride) +
                   " is smaller than the element size " + std::to_string(elementBytes);
        }
        const uint64_t stride = declaredStride != 0 ? declaredStride : elementBytes;
        problem =
            rangeProblem(model, accessor.bufferView, accessor.byteOffset, accessor.count, stride, elementBytes);
        if (!problem.empty()) return problem;
    }
    if (accessor.sparse.isSparse) return sparseProblem(model, accessor, elementBytes);
    return {};
}

std::vector<float> readAccessorFloats(const tinygltf::Model& model, int index) {
    const tinygltf::Accessor& accessor = model.accessors[size_t(index)];
    const uint32_t components = accessorComponents(accessor.type);
    std::vector<float> values(size_t(accessor.count) * components, 0.0f);
    forEachElement(model, accessor, [&](uint64_t i, const uint8_t* element, const Layout& layout) {
        for (uint32_t c = 0; c < components; ++c) {
            values[size_t(i) * components + c] =
                readFloat(element + c * layout.componentBytes, layout.componentType, layout.normalized);
        }
    });
    return values;
}

std::vector<uint32_t> readAccessorIndices(const tinygltf::Model& model, int index) {
    const tinygltf::Accessor& accessor = model.accessors[size_t(index)];
    std::vector<uint32_t> values(size_t(accessor.count), 0);
    forEachElement(model, accessor, [&](uint64_t i, const uint8_t* element, const Layout& layout) {
        values[size_t(i)] = readUnsigned(element, layout.componentType);
    });
    return values;
}

} // namespace penumbra
