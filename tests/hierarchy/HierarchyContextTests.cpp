// SPDX-License-Identifier: MIT
#include "penumbra/hierarchy/HierarchyContext.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <vector>

namespace penumbra {
namespace {

void expectMatNear(const glm::mat4& a, const glm::mat4& b, float eps = 1e-5f) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], eps) << "column " << c << " row " << r;
}

void expectVecNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

glm::mat4 trs(const glm::vec3& t, float angle, const glm::vec3& axis, const glm::vec3& s) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), t);
    m = glm::rotate(m, angle, axis);
    return glm::scale(m, s);
}

Transform makeTransform(const glm::vec3& t, float angle, const glm::vec3& axis, const glm::vec3& s) {
    Transform x;
    x.position = t;
    x.rotation = glm::angleAxis(angle, glm::normalize(axis));
    x.scale = s;
    return x;
}

TEST(HierarchyContext, LocalMatchesTranslateRotateScale) {
    const Transform t = makeTransform({1, 2, 3}, 0.7f, {1, 1, 0}, {2, 3, 4});
    expectMatNear(t.local(), trs({1, 2, 3}, 0.7f, glm::normalize(glm::vec3(1, 1, 0)), {2, 3, 4}));
}

TEST(HierarchyContext, ThreeLevelChainMatchesExplicitProduct) {
    HierarchyContext ctx;
    const Entity a = ctx.createEntity("a");
    const Entity b = ctx.createEntity("b");
    const Entity c = ctx.createEntity("c");
    // Create the child before the parent link, so the order has to be rebuilt.
    ASSERT_TRUE(ctx.setParent(c, b));
    ASSERT_TRUE(ctx.setParent(b, a));
    ctx.add(a, makeTransform({1, 0, 0}, 0.5f, {0, 1, 0}, {2, 2, 2}));
    ctx.add(b, makeTransform({0, 3, 0}, -1.2f, {1, 0, 0}, {1, 0.5f, 1}));
    ctx.add(c, makeTransform({0, 0, -2}, 2.0f, {0, 0, 1}, {3, 1, 1}));
    ctx.updateTransforms(0.0, 0.0);

    const glm::mat4 ma = trs({1, 0, 0}, 0.5f, {0, 1, 0}, {2, 2, 2});
    const glm::mat4 mb = trs({0, 3, 0}, -1.2f, {1, 0, 0}, {1, 0.5f, 1});
    const glm::mat4 mc = trs({0, 0, -2}, 2.0f, {0, 0, 1}, {3, 1, 1});
    expectMatNear(ctx.get<Transform>(a)->world, ma);
    expectMatNear(ctx.get<Transform>(b)->world, ma * mb);
    expectMatNear(ctx.get<Transform>(c)->world, ma * mb * mc);
}

TEST(HierarchyContext, HandWorkedPoint) {
    // Parent: rotate 90 degrees about +Y (x -> -z), then translate (0,0,5).
    // Child at local (1,0,0): rotated to (0,0,-1), translated to (0,0,4).
    HierarchyContext ctx;
    const Entity parent = ctx.createEntity();
    const Entity child = ctx.createEntity();
    ctx.add(parent, makeTransform({0, 0, 5}, glm::radians(90.0f), {0, 1, 0}, {1, 1, 1}));
    ctx.add(child, makeTransform({1, 0, 0}, 0.0f, {0, 1, 0}, {1, 1, 1}));
    ASSERT_TRUE(ctx.setParent(child, parent));
    ctx.updateTransforms(0.0, 0.0);
    const glm::mat4& world = ctx.get<Transform>(child)->world;
    expectVecNear(glm::vec3(world[3]), {0, 0, 4});
    expectVecNear(glm::vec3(world * glm::vec4(0, 0, 0, 1)), {0, 0, 4});
    // The child's +X axis now points along -Z.
    expectVecNear(glm::vec3(world * glm::vec4(1, 0, 0, 0)), {0, 0, -1});
}

TEST(HierarchyContext, ParentWithoutTransformPassesThrough) {
    HierarchyContext ctx;
    const Entity root = ctx.createEntity();
    const Entity group = ctx.createEntity();
    const Entity leaf = ctx.createEntity();
    ctx.add(root, makeTransform({0, 1, 0}, 0.0f, {0, 1, 0}, {1, 1, 1}));
    ctx.add(leaf, makeTransform({2, 0, 0}, 0.0f, {0, 1, 0}, {1, 1, 1}));
    ctx.setParent(group, root);
    ctx.setParent(leaf, group);
    ctx.updateTransforms(0.0, 0.0);
    expectVecNear(glm::vec3(ctx.get<Transform>(leaf)->world[3]), {2, 1, 0});

    const Entity orphan = ctx.createEntity();
    ctx.add(orphan, makeTransform({0, 0, 7}, 0.0f, {0, 1, 0}, {1, 1, 1}));
    ctx.updateTransforms(0.0, 0.0);
    expectVecNear(glm::vec3(ctx.get<Transform>(orphan)->world[3]), {0, 0, 7});
}

TEST(HierarchyContext, Reparenting) {
    HierarchyContext ctx;
    const Entity p1 = ctx.createEntity();
    const Entity p2 = ctx.createEntity();
    const Entity child = ctx.createEntity();
    ctx.add(p1, makeTransform({10, 0, 0}, 0.0f, {0, 1, 0}, {1, 1, 1}));
    ctx.add(p2, makeTransform({0, 20, 0}, 0.0f, {0, 1, 0}, {1, 1, 1}));
    ctx.add(child, makeTransform({1, 0, 0}, 0.0f, {0, 1, 0}, {1, 1, 1}));

    ASSERT_TRUE(ctx.setParent(child, p1));
    EXPECT_EQ(ctx.parent(child), p1);
    ASSERT_EQ(ctx.children(p1).size(), 1u);
    ctx.updateTransforms(0.0, 0.0);
    expectVecNear(glm::vec3(ctx.get<Transform>(child)->world[3]), {11, 0, 0});

    ASSERT_TRUE(ctx.setParent(child, p2));
    EXPECT_EQ(ctx.parent(child), p2);
    EXPECT_TRUE(ctx.children(p1).empty());
    ASSERT_EQ(ctx.children(p2).size(), 1u);
    EXPECT_EQ(ctx.children(p2)[0], child);
    ctx.updateTransforms(0.0, 0.0);
    expectVecNear(glm::vec3(ctx.get<Transform>(child)->world[3]), {1, 20, 0});

    ASSERT_TRUE(ctx.setParent(child, Entity{}));
    EXPECT_TRUE(ctx.parent(child).isNull());
    EXPECT_TRUE(ctx.children(p2).empty());
    ctx.updateTransforms(0.0, 0.0);
    expectVecNear(glm::vec3(ctx.get<Transform>(child)->world[3]), {1, 0, 0});
    EXPECT_EQ(ctx.roots().size(), 3u);
}

TEST(HierarchyContext, ChildrenKeepInsertionOrder) {
    HierarchyContext ctx;
    const Entity p = ctx.createEntity();
    std::vector<Entity> kids;
    for (int i = 0; i < 5; ++i) {
        kids.push_back(ctx.createEntity());
        ctx.setParent(kids.back(), p);
    }
    ctx.setParent(kids[1], Entity{});
    const std::vector<Entity> expected{kids[0], kids[2], kids[3], kids[4]};
    const std::span<const Entity> got = ctx.children(p);
    EXPECT_EQ(std::vector<Entity>(got.begin(), got.end()), expected);
}

TEST(HierarchyContext, RejectsCycles) {
    HierarchyContext ctx;
    const Entity a = ctx.createEntity();
    const Entity b = ctx.createEntity();
    const Entity c = ctx.createEntity();
    ASSERT_TRUE(ctx.setParent(b, a));
    ASSERT_TRUE(ctx.setParent(c, b));
    EXPECT_FALSE(ctx.setParent(a, c));
    EXPECT_FALSE(ctx.setParent(a, b));
    EXPECT_FALSE(ctx.setParent(a, a));
    EXPECT_TRUE(ctx.parent(a).isNull());
    EXPECT_EQ(ctx.parent(b), a);
    EXPECT_EQ(ctx.parent(c), b);
    EXPECT_TRUE(ctx.setParent(c, a)); // not a cycle
    EXPECT_EQ(ctx.children(a).size(), 2u);
}

TEST(HierarchyContext, DestroyRemovesDescendantsAndComponents) {
    HierarchyContext ctx;
    const Entity keep = ctx.createEntity("keep");
    const Entity root = ctx.createEntity("root");
    const Entity mid = ctx.createEntity("mid");
    const Entity leaf = ctx.createEntity("leaf");
    ctx.setParent(root, keep);
    ctx.setParent(mid, root);
    ctx.setParent(leaf, mid);
    for (Entity e : {keep, root, mid, leaf}) {
        ctx.add(e, Transform{});
        ctx.add(e, Light{});
    }
    EXPECT_EQ(ctx.name(leaf), "leaf");
    EXPECT_EQ(ctx.entityCount(), 4u);

    ctx.destroyEntity(root);
    EXPECT_EQ(ctx.entityCount(), 1u);
    for (Entity e : {root, mid, leaf}) {
        EXPECT_FALSE(ctx.isAlive(e));
        EXPECT_EQ(ctx.get<Transform>(e), nullptr);
        EXPECT_FALSE(ctx.has<Light>(e));
        EXPECT_TRUE(ctx.name(e).empty());
        EXPECT_EQ(ctx.add(e, Camera{}), nullptr);
        EXPECT_FALSE(ctx.setParent(e, keep));
        EXPECT_TRUE(ctx.children(e).empty());
    }
    EXPECT_TRUE(ctx.children(keep).empty());
    EXPECT_TRUE(ctx.has<Light>(keep));
    EXPECT_EQ(ctx.name(keep), "keep");
    int lights = 0;
    ctx.each<Light>([&](Entity, Light&) { ++lights; });
    EXPECT_EQ(lights, 1);

    // Reused slots get new generations; the stale handles stay dead.
    const Entity fresh1 = ctx.createEntity();
    const Entity fresh2 = ctx.createEntity();
    const Entity fresh3 = ctx.createEntity();
    for (Entity stale : {root, mid, leaf}) {
        EXPECT_FALSE(ctx.isAlive(stale));
        EXPECT_NE(stale, fresh1);
        EXPECT_NE(stale, fresh2);
        EXPECT_NE(stale, fresh3);
    }
    EXPECT_FALSE(ctx.has<Transform>(fresh1));
    ctx.destroyEntity(root); // no-op
    EXPECT_EQ(ctx.entityCount(), 4u);
    ctx.updateTransforms(0.0, 0.0);
}

TEST(HierarchyContext, TickRunsBeforeWorldUpdate) {
    HierarchyContext ctx;
    const Entity parent = ctx.createEntity();
    const Entity child = ctx.createEntity();
    ctx.setParent(child, parent);
    ctx.add(parent, Transform{});
    ctx.add(child, makeTransform({1, 0, 0}, 0.0f, {0, 1, 0}, {1, 1, 1}));
    double seenTime = -1.0, seenDt = -1.0;
    ctx.add(parent, Tick{[&](Entity e, Transform& t, double time, double dt) {
                EXPECT_EQ(e, parent);
                seenTime = time;
                seenDt = dt;
                t.position = glm::vec3(0.0f, float(time), 0.0f);
            }});
    ctx.updateTransforms(3.0, 0.5);
    EXPECT_EQ(seenTime, 3.0);
    EXPECT_EQ(seenDt, 0.5);
    // The same update already sees the position the callback wrote, also in the child.
    expectVecNear(glm::vec3(ctx.get<Transform>(parent)->world[3]), {0, 3, 0});
    expectVecNear(glm::vec3(ctx.get<Transform>(child)->world[3]), {1, 3, 0});
}

TEST(HierarchyContext, TickMayDestroyEntitiesAndItself) {
    HierarchyContext ctx;
    const Entity victim = ctx.createEntity();
    const Entity self = ctx.createEntity();
    ctx.add(victim, Transform{});
    ctx.add(self, Transform{});
    int victimTicks = 0;
    ctx.add(victim, Tick{[&](Entity, Transform&, double, double) { ++victimTicks; }});
    ctx.add(self, Tick{[&](Entity e, Transform&, double, double) {
                ctx.destroyEntity(victim);
                ctx.remove<Tick>(e);
            }});
    ctx.updateTransforms(0.0, 0.0);
    ctx.updateTransforms(0.0, 0.0);
    EXPECT_FALSE(ctx.isAlive(victim));
    EXPECT_FALSE(ctx.has<Tick>(self));
    EXPECT_LE(victimTicks, 1);
}

TEST(HierarchyContext, DeepChainUpdatesInOnePass) {
    HierarchyContext ctx;
    std::vector<Entity> chain;
    for (int i = 0; i < 1000; ++i) {
        chain.push_back(ctx.createEntity());
        ctx.add(chain.back(), makeTransform({1, 0, 0}, 0.0f, {0, 1, 0}, {1, 1, 1}));
    }
    // The root is the last slot, so slot order is the reverse of hierarchy order.
    for (int i = 0; i < 999; ++i) ASSERT_TRUE(ctx.setParent(chain[i], chain[i + 1]));
    ctx.updateTransforms(0.0, 0.0);
    expectVecNear(glm::vec3(ctx.get<Transform>(chain.front())->world[3]), {1000, 0, 0}, 1e-3f);
    expectVecNear(glm::vec3(ctx.get<Transform>(chain.back())->world[3]), {1, 0, 0});
}

} // namespace
} // namespace penumbra
