// SPDX-License-Identifier: MIT
// The post chain's frame graph, compiled without a device: which passes run, in which order, and
// how many allocations the transient images need.
#include "render/graph/FrameGraph.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace penumbra {
namespace {

using Names = std::vector<std::string>;

struct Chain {
    FrameGraph graph;
    FrameGraph::Id hdr, target, state;
    Chain() {
        graph.reset({64, 32});
        hdr = graph.importImage("hdr", {}, VK_IMAGE_ASPECT_COLOR_BIT, {}, {}, false);
        target = graph.importImage("target", {}, VK_IMAGE_ASPECT_COLOR_BIT, {}, {}, true);
        state = graph.importBuffer("state", VK_NULL_HANDLE, {}, {}, false);
    }
    void pass(const std::string& name, std::vector<FrameGraph::Use> uses) {
        graph.addPass(name, std::move(uses), [](VkCommandBuffer, const FrameGraph&) {});
    }
    Names compile() {
        std::string why;
        EXPECT_TRUE(graph.compile(&why)) << why;
        return graph.schedule();
    }
};

// Auto exposure as the chain declares it: histogram and adapt write the state the tone mapper reads.
void exposureChain(Chain& c, bool toneMapperReadsState) {
    c.pass("histogram", {{c.hdr, GraphAccess::SampledCompute}, {c.state, GraphAccess::StorageReadWriteCompute}});
    c.pass("adapt", {{c.state, GraphAccess::StorageReadWriteCompute}});
    std::vector<FrameGraph::Use> uses{{c.hdr, GraphAccess::SampledFragment}, {c.target, GraphAccess::ColorWrite}};
    if (toneMapperReadsState) uses.push_back({c.state, GraphAccess::StorageReadFragment});
    c.pass("tonemap", uses);
}

TEST(FrameGraph, RunsTheProducersOfWhatIsRead) {
    Chain c;
    exposureChain(c, true);
    EXPECT_EQ(c.compile(), (Names{"histogram", "adapt", "tonemap"}));
}

TEST(FrameGraph, RemovingTheReadDropsTheProducers) {
    Chain c;
    exposureChain(c, false);
    EXPECT_EQ(c.compile(), (Names{"tonemap"}));
}

TEST(FrameGraph, OrdersProducersBeforeConsumersWhateverTheDeclarationOrder) {
    Chain c;
    const FrameGraph::Id half = c.graph.createImage("half", {.scale = 0.5f});
    const FrameGraph::Id quarter = c.graph.createImage("quarter", {.scale = 0.25f});
    const FrameGraph::Id upsampled = c.graph.createImage("upsampled", {.scale = 0.5f});
    // A bloom-like chain declared back to front, and a pass whose image nobody reads.
    c.pass("combine", {{c.hdr, GraphAccess::SampledFragment}, {upsampled, GraphAccess::SampledFragment},
                       {c.target, GraphAccess::ColorWrite}});
    c.pass("up", {{quarter, GraphAccess::SampledFragment}, {half, GraphAccess::SampledFragment},
                  {upsampled, GraphAccess::ColorWrite}});
    c.pass("down2", {{half, GraphAccess::SampledFragment}, {quarter, GraphAccess::ColorWrite}});
    c.pass("down1", {{c.hdr, GraphAccess::SampledFragment}, {half, GraphAccess::ColorWrite}});
    c.pass("unused", {{c.hdr, GraphAccess::SampledCompute}, {c.graph.createImage("x", {}), GraphAccess::StorageWriteCompute}});
    EXPECT_EQ(c.compile(), (Names{"down1", "down2", "up", "combine"}));
    EXPECT_EQ(c.graph.image(half).extent.width, 32u);
    EXPECT_EQ(c.graph.image(quarter).extent.height, 8u);
    // half (down1 .. up) and upsampled (up .. combine) overlap at "up": two allocations of that size.
    EXPECT_EQ(c.graph.allocationCount(), 3u);
}

TEST(FrameGraph, AliasesTransientsWhoseLifetimesDoNotOverlap) {
    Chain c;
    const FrameGraph::Id a = c.graph.createImage("a", {}), b = c.graph.createImage("b", {}),
                         d = c.graph.createImage("d", {}), small = c.graph.createImage("small", {.scale = 0.5f});
    c.pass("p1", {{c.hdr, GraphAccess::SampledFragment}, {a, GraphAccess::ColorWrite}});
    c.pass("p2", {{a, GraphAccess::SampledFragment}, {b, GraphAccess::ColorWrite}});
    c.pass("p3", {{b, GraphAccess::SampledFragment}, {d, GraphAccess::ColorWrite}}); // a is dead: d takes its memory
    c.pass("p4", {{d, GraphAccess::SampledFragment}, {small, GraphAccess::ColorWrite}}); // another size
    c.pass("p5", {{small, GraphAccess::SampledFragment}, {b, GraphAccess::SampledFragment}, {c.target, GraphAccess::ColorWrite}});
    EXPECT_EQ(c.compile().size(), 5u);
    EXPECT_EQ(c.graph.allocationCount(), 3u); // {a, d}, b, small
}

TEST(FrameGraph, RejectsACycleAndABufferUsedAsAnImage) {
    Chain c;
    const FrameGraph::Id x = c.graph.createImage("x", {}), y = c.graph.createImage("y", {});
    c.pass("p", {{x, GraphAccess::SampledFragment}, {y, GraphAccess::ColorWrite}});
    c.pass("q", {{y, GraphAccess::SampledFragment}, {x, GraphAccess::ColorWrite}, {c.target, GraphAccess::ColorWrite}});
    std::string why;
    EXPECT_FALSE(c.graph.compile(&why));
    EXPECT_NE(why.find("cycle"), std::string::npos) << why;
    Chain d;
    d.pass("p", {{d.state, GraphAccess::ColorWrite}, {d.target, GraphAccess::ColorWrite}});
    EXPECT_FALSE(d.graph.compile(&why));
    EXPECT_NE(why.find("as an image"), std::string::npos) << why;
}

} // namespace
} // namespace penumbra
